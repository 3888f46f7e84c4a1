#include "input/wacom_intuos_decoder.hpp"

#include <numbers>

namespace hexpen::input {
namespace {

constexpr std::uint8_t kPenReport = 2, kCintiqReport = 16;

}  // namespace

Tool wacom_intuos_tool(std::uint32_t id) {
  switch (id) {
    case 0x812: case 0x801: case 0x12802: case 0x012:
      return Tool::Pencil;
    case 0x832: case 0x032:
      return Tool::Brush;
    case 0x007: case 0x09c: case 0x094: case 0x017: case 0x806:
      return Tool::Mouse;
    case 0x096: case 0x097: case 0x006:
      return Tool::Lens;
    case 0x82a: case 0x84a: case 0x85a: case 0x91a: case 0xd1a: case 0x0fa: case 0x82b:
    case 0x81b: case 0x91b: case 0x80c: case 0x80a: case 0x90a: case 0x1480a: case 0x1090a:
    case 0x1080c: case 0x1084a: case 0x1680a: case 0x1880a: case 0x1080a:
      return Tool::Eraser;
    case 0xd12: case 0x912: case 0x112: case 0x913: case 0x902: case 0x10902:
      return Tool::Airbrush;
    default:
      return Tool::Pen;  // the driver's default too
  }
}

std::optional<PenSample> WacomIntuosDecoder::decode(std::span<const std::uint8_t> d, std::int64_t time_us) {
  if (d.size() < 10 || (d[0] != kPenReport && d[0] != kCintiqReport)) return std::nullopt;
  const std::uint8_t status = d[1];
  PenSample s;
  s.time_us = time_us;

  if ((status & 0xfc) == 0xc0) {  // enter: the tool's ID and serial
    serial_ = ((d[3] & 0x0fu) << 28) | (std::uint32_t(d[4]) << 20) | (std::uint32_t(d[5]) << 12) |
              (std::uint32_t(d[6]) << 4) | (d[7] >> 4);
    tool_id_ = (std::uint32_t(d[2]) << 4) | (d[3] >> 4) | ((d[7] & 0x0fu) << 16) | ((d[8] & 0xf0u) << 8);
    tool_ = wacom_intuos_tool(tool_id_);
    last_pen_ = {};
    return std::nullopt;  // the driver reports nothing for it
  }
  if ((status & 0xfe) == 0x20) return std::nullopt;  // in range: too high to report
  if ((status & 0xfe) == 0x80) {                      // exit
    if (!tool_id_) return std::nullopt;
    tool_id_ = 0;
    s.serial = serial_;
    return s;  // the proximity-out sample
  }
  if (!tool_id_) return std::nullopt;  // data before the enter packet
  if (model_.needs_ready_bit && !(status & 0x40)) return std::nullopt;

  std::uint32_t x = (std::uint32_t(d[2]) << 8) | d[3];
  std::uint32_t y = (std::uint32_t(d[4]) << 8) | d[5];
  std::uint32_t distance = d[9] >> 2;
  if (model_.intuos3_or_later) {
    x = (x << 1) | ((d[9] >> 1) & 1);
    y = (y << 1) | (d[9] & 1);
  } else {
    distance >>= 1;
  }
  s.in_proximity = true;
  s.tool = tool_;
  s.serial = serial_;
  s.x_mm = double(x) / model_.units_per_mm;
  s.y_mm = double(y) / model_.units_per_mm;
  s.distance = distance;
  const unsigned type = (status >> 1) & 0x0f;
  const bool pen_tool = tool_ != Tool::Mouse && tool_ != Tool::Lens;
  if (type <= 3 && pen_tool) {  // a pen packet
    std::int32_t pressure = (d[6] << 3) | ((d[7] & 0xC0) >> 5) | (status & 1);
    if (model_.pressure_max < 2047) pressure >>= 1;
    last_raw_pressure_ = pressure;
    s.pressure = std::min(1.0, double(pressure) / model_.pressure_max);
    // 7-bit tilt centred on 64, at 57 units per radian (about a degree each).
    const double per_degree = 57.0 * std::numbers::pi / 180.0;
    s.tilt_x_deg = ((((d[7] << 1) & 0x7e) | (d[8] >> 7)) - 64) / per_degree;
    s.tilt_y_deg = ((d[8] & 0x7f) - 64) / per_degree;
    s.contact = pressure > 10;  // the driver's touch threshold
    s.buttons = pen_buttons(s.contact, status & 2, status & 4);
    last_pen_ = s;
  } else if (pen_tool) {
    // An airbrush wheel or marker rotation packet: pressure, tilt and buttons stay as the last
    // pen packet left them (the driver reports only what changed).
    s.pressure = last_pen_.pressure;
    s.tilt_x_deg = last_pen_.tilt_x_deg;
    s.tilt_y_deg = last_pen_.tilt_y_deg;
    s.contact = last_pen_.contact;
    s.buttons = last_pen_.buttons;
  } else {
    last_raw_pressure_ = 0;
  }
  return s;
}

}  // namespace hexpen::input
