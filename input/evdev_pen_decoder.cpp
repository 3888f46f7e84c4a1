#include "input/evdev_pen_decoder.hpp"

#include <linux/input-event-codes.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hexpen::input {
namespace {

struct ToolKey {
  std::uint16_t code;
  Tool tool;
};
// Eraser first: a pen that flips to its eraser may report both for one frame.
constexpr ToolKey kToolKeys[] = {
    {BTN_TOOL_RUBBER, Tool::Eraser}, {BTN_TOOL_PEN, Tool::Pen},     {BTN_TOOL_BRUSH, Tool::Brush},
    {BTN_TOOL_PENCIL, Tool::Pencil}, {BTN_TOOL_AIRBRUSH, Tool::Airbrush},
    {BTN_TOOL_MOUSE, Tool::Mouse},   {BTN_TOOL_LENS, Tool::Lens},   {BTN_TOOL_FINGER, Tool::Finger},
};

}  // namespace

EvdevPenDecoder::EvdevPenDecoder(const EvdevDevice& device) : device_(device) {
  // Until the first event of an axis arrives, it sits at its minimum (pressure 0, no hover).
  for (const auto& [code, info] : device_.abs)
    if (code < abs_.size()) abs_[code] = info.minimum;
}

double EvdevPenDecoder::to_mm(std::uint16_t code, int value) const {
  auto it = device_.abs.find(code);
  if (it == device_.abs.end()) return value;
  double units = value - it->second.minimum;
  return it->second.resolution > 0 ? units / it->second.resolution : units;
}

double EvdevPenDecoder::to_degrees(std::uint16_t code, int value) const {
  auto it = device_.abs.find(code);
  // Without a resolution the kernel's Wacom tilt axes are in degrees already (-64..63).
  if (it == device_.abs.end() || it->second.resolution <= 0) return value;
  return value / static_cast<double>(it->second.resolution) * 180.0 / std::numbers::pi;
}

double EvdevPenDecoder::normalised(std::uint16_t code, int value) const {
  auto it = device_.abs.find(code);
  if (it == device_.abs.end() || it->second.maximum <= it->second.minimum) return 0;
  double t = double(value - it->second.minimum) / (it->second.maximum - it->second.minimum);
  return std::clamp(t, 0.0, 1.0);
}

PenSample EvdevPenDecoder::make_sample(std::int64_t time_us) const {
  PenSample s;
  s.time_us = time_us;
  for (const auto& tk : kToolKeys)
    if (key_[tk.code]) {
      s.tool = tk.tool;
      break;
    }
  s.in_proximity = s.tool != Tool::None;
  s.x_mm = to_mm(ABS_X, abs_[ABS_X]);
  s.y_mm = to_mm(ABS_Y, abs_[ABS_Y]);
  s.pressure = normalised(ABS_PRESSURE, abs_[ABS_PRESSURE]);
  s.tilt_x_deg = to_degrees(ABS_TILT_X, abs_[ABS_TILT_X]);
  s.tilt_y_deg = to_degrees(ABS_TILT_Y, abs_[ABS_TILT_Y]);
  s.distance = abs_[ABS_DISTANCE];
  s.serial = serial_;
  // Devices without BTN_TOUCH signal contact only through pressure.
  s.contact = device_.has_key(BTN_TOUCH) ? key_[BTN_TOUCH] : s.pressure > 0;
  if (s.contact) s.buttons |= kTip;
  if (key_[BTN_STYLUS]) s.buttons |= kBarrel1;
  if (key_[BTN_STYLUS2]) s.buttons |= kBarrel2;
  if (key_[BTN_STYLUS3]) s.buttons |= kBarrel3;
  if (!s.in_proximity) s.contact = false, s.buttons = 0;
  return s;
}

std::optional<PenSample> EvdevPenDecoder::feed(const EvdevEvent& ev) {
  if (ev.type == EV_SYN) {
    if (ev.code == SYN_DROPPED) {
      dropping_ = true;
      return std::nullopt;
    }
    if (ev.code != SYN_REPORT) return std::nullopt;
    if (dropping_) {  // the frame was incomplete: its events were discarded
      dropping_ = false;
      frame_has_events_ = false;
      return std::nullopt;
    }
    if (!frame_has_events_) return std::nullopt;
    frame_has_events_ = false;
    ++frames_;
    PenSample s = make_sample(ev.time_us);
    bool report = s.in_proximity || was_in_proximity_;
    was_in_proximity_ = s.in_proximity;
    if (!report) return std::nullopt;
    return s;
  }
  if (dropping_) return std::nullopt;
  frame_has_events_ = true;
  if (ev.type == EV_ABS && ev.code < abs_.size()) abs_[ev.code] = ev.value;
  else if (ev.type == EV_KEY && ev.code < key_.size()) key_[ev.code] = ev.value != 0;
  else if (ev.type == EV_MSC && ev.code == MSC_SERIAL) serial_ = static_cast<std::uint32_t>(ev.value);
  return std::nullopt;
}

}  // namespace hexpen::input
