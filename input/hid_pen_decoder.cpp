#include "input/hid_pen_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hexpen::input {
namespace {

constexpr std::uint16_t kDigitizer = 0x0D, kWacomDigitizer = 0xFF0D;
constexpr std::uint16_t kDesktop = 0x01, kWacomDesktop = 0xFF01;

bool digitizer_usage(std::uint32_t usage, std::uint16_t id) {
  return usage == hid_usage(kDigitizer, id) || usage == hid_usage(kWacomDigitizer, id);
}
// Wacom's mirror writes Generic Desktop usages inside its digitizer page as 0x01nn
// (X is 0xFF0D:0130), or on a page of their own (0xFF01).
bool desktop_usage(std::uint32_t usage, std::uint16_t id) {
  return usage == hid_usage(kDesktop, id) || usage == hid_usage(kWacomDesktop, id) ||
         usage == hid_usage(kWacomDigitizer, static_cast<std::uint16_t>(0x0100 | id));
}

bool in_pen_collection(const HidField& f) {
  for (std::uint32_t c : f.collections)
    if (digitizer_usage(c, 0x22) || digitizer_usage(c, 0x04) || digitizer_usage(c, 0x05))
      return false;  // finger, touch screen, touch pad
  for (std::uint32_t c : f.collections)
    if (digitizer_usage(c, 0x20) || digitizer_usage(c, 0x02) || digitizer_usage(c, 0x01)) return true;
  return false;
}

// mm per physical unit for a length unit (system 1 SI: cm, 3 English: inch), 0 for others.
double mm_per_unit(const HidField& f) {
  const std::uint32_t system = f.unit & 0xf, length = (f.unit >> 4) & 0xf;
  if (length != 1) return 0;
  const double base = system == 1 ? 10.0 : system == 3 ? 25.4 : 0.0;  // cm or inch
  return base * std::pow(10.0, f.unit_exponent);
}

// Degrees per physical unit for a rotation unit (system 2 SI: radians, 4 English: degrees);
// without a rotation unit the value is taken as degrees.
double degrees_per_unit(const HidField& f) {
  const std::uint32_t system = f.unit & 0xf, rotation = (f.unit >> 4) & 0xf;
  const double base = rotation == 1 && system == 2 ? 180.0 / std::numbers::pi : 1.0;
  return base * std::pow(10.0, f.unit_exponent);
}

double normalised(const HidField* f, std::int32_t v) {
  if (!f || f->logical_max <= f->logical_min) return 0;
  double t = (double(v) - f->logical_min) / (double(f->logical_max) - f->logical_min);
  return std::clamp(t, 0.0, 1.0);
}

}  // namespace

HidPenDecoder::HidPenDecoder(const HidDescriptor& descriptor) : descriptor_(descriptor) {
  bool any_invert = false;
  for (const auto& f : descriptor_.fields)
    if (digitizer_usage(f.usage, 0x3C)) any_invert = true;

  auto linear_axis = [](const HidField& f, double per_unit) {
    Axis a;
    a.field = &f;
    double logical = double(f.logical_max) - f.logical_min;
    double physical = double(f.physical_max) - f.physical_min;
    double unit_per_logical = logical > 0 && physical > 0 ? physical / logical : 1.0;
    a.scale = unit_per_logical * per_unit;
    a.offset = f.physical_min * per_unit - f.logical_min * a.scale;
    return a;
  };

  for (const auto& f : descriptor_.fields) {
    if (f.kind != HidField::Kind::Input || f.constant || !f.variable || f.usage == 0) continue;
    if (!in_pen_collection(f)) continue;
    PenReport* pen = nullptr;
    for (auto& p : pens_)
      if (p.report_id == f.report_id) pen = &p;
    if (!pen) {
      pens_.push_back({});
      pen = &pens_.back();
      pen->report_id = f.report_id;
    }
    const std::uint32_t u = f.usage;
    if (desktop_usage(u, 0x30) && !pen->x.field) {
      double mm = mm_per_unit(f);
      pen->x = linear_axis(f, mm > 0 ? mm : 1.0);
      if (mm <= 0) pen->x.offset = -double(f.logical_min), pen->x.scale = 1;  // no unit: logical units
    } else if (desktop_usage(u, 0x31) && !pen->y.field) {
      double mm = mm_per_unit(f);
      pen->y = linear_axis(f, mm > 0 ? mm : 1.0);
      if (mm <= 0) pen->y.offset = -double(f.logical_min), pen->y.scale = 1;
    } else if (digitizer_usage(u, 0x3D) && !pen->tilt_x.field) {
      pen->tilt_x = linear_axis(f, degrees_per_unit(f));
    } else if (digitizer_usage(u, 0x3E) && !pen->tilt_y.field) {
      pen->tilt_y = linear_axis(f, degrees_per_unit(f));
    } else if (digitizer_usage(u, 0x30) && !pen->pressure) {
      pen->pressure = &f;
    } else if (digitizer_usage(u, 0x32) && !pen->in_range) {
      pen->in_range = &f;
    } else if (digitizer_usage(u, 0x42)) {
      if (!pen->tip) pen->tip = &f;
      else if (!pen->second_tip) pen->second_tip = &f;  // kSecondTipSwitchButton
    } else if (digitizer_usage(u, 0x44) && !pen->barrel) {
      pen->barrel = &f;
    } else if (digitizer_usage(u, 0x5A) && !pen->secondary_barrel) {
      pen->secondary_barrel = &f;
    } else if (digitizer_usage(u, 0x3C) && !pen->invert) {
      pen->invert = &f;
    } else if (digitizer_usage(u, 0x45) && !pen->eraser) {
      pen->eraser = &f;
    } else if (digitizer_usage(u, 0x5B) && !pen->serial) {
      pen->serial = &f;
    }
  }
  // A report is a pen report when it places a tip: X, Y and a tip switch or In Range.
  std::erase_if(pens_, [](const PenReport& p) { return !p.x.field || !p.y.field || (!p.tip && !p.in_range); });
  for (auto& p : pens_) p.eraser_is_button = p.eraser && !any_invert;  // kEraserWithoutInvert
}

bool HidPenDecoder::has_tilt() const {
  for (const auto& p : pens_)
    if (p.tilt_x.field || p.tilt_y.field) return true;
  return false;
}

std::optional<PenSample> HidPenDecoder::decode(std::span<const std::uint8_t> report, std::int64_t time_us) {
  if (report.empty()) return std::nullopt;
  const std::uint8_t id = descriptor_.uses_report_ids ? report[0] : 0;
  const PenReport* pen = nullptr;
  for (const auto& p : pens_)
    if (p.report_id == id) pen = &p;
  if (!pen) return std::nullopt;
  if (report.size() < descriptor_.input_report_bytes(id)) return std::nullopt;  // truncated

  const bool ids = descriptor_.uses_report_ids;
  auto value = [&](const HidField* f) { return f ? hid_field_value(*f, report, ids) : 0; };
  auto axis = [&](const Axis& a) { return a.field ? hid_field_value(*a.field, report, ids) * a.scale + a.offset : 0.0; };

  PenSample s;
  s.time_us = time_us;
  last_raw_pressure_ = value(pen->pressure);
  s.pressure = normalised(pen->pressure, last_raw_pressure_);
  const bool tip = value(pen->tip) != 0;
  const bool eraser_bit = value(pen->eraser) != 0;
  const bool invert = value(pen->invert) != 0;
  s.contact = tip || (!pen->eraser_is_button && eraser_bit);
  bool in_range = pen->in_range ? value(pen->in_range) != 0 : (s.contact || s.pressure > 0);
  in_range = in_range || s.contact;  // kInRangeFromContact
  s.in_proximity = in_range;
  if (!in_range) {
    if (!in_proximity_) return std::nullopt;
    in_proximity_ = false;
    return s;  // the proximity-out sample
  }
  in_proximity_ = true;
  s.tool = invert || (!pen->eraser_is_button && eraser_bit) ? Tool::Eraser : Tool::Pen;
  s.x_mm = axis(pen->x);
  s.y_mm = axis(pen->y);
  s.tilt_x_deg = axis(pen->tilt_x);
  s.tilt_y_deg = axis(pen->tilt_y);
  s.serial = static_cast<std::uint32_t>(value(pen->serial));
  s.buttons = pen_buttons(s.contact, value(pen->barrel),
                          value(pen->secondary_barrel) || value(pen->second_tip) ||
                              (pen->eraser_is_button && eraser_bit));
  return s;
}

}  // namespace hexpen::input
