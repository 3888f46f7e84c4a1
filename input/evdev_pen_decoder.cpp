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
  missing_tool_keys_ = true;
  for (const auto& tk : kToolKeys)
    if (device_.has_key(tk.code)) missing_tool_keys_ = false;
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

PenSample EvdevPenDecoder::make_sample(std::int64_t time_us) {
  PenSample s;
  s.time_us = time_us;
  for (const auto& tk : kToolKeys)  // kPenAndEraser: the eraser comes first
    if (key_[tk.code]) {
      s.tool = tk.tool;
      break;
    }
  if (missing_tool_keys_) s.tool = Tool::Pen;  // kMissingToolPen: a frame means a pen is there
  s.in_proximity = s.tool != Tool::None;
  s.x_mm = to_mm(ABS_X, abs_[ABS_X]);
  s.y_mm = to_mm(ABS_Y, abs_[ABS_Y]);
  const bool has_pressure = device_.has_abs(ABS_PRESSURE);
  const int raw = abs_[ABS_PRESSURE];
  if (has_pressure && s.in_proximity) {
    const AbsInfo& p = device_.abs.at(ABS_PRESSURE);
    const double range = std::max(1, p.maximum - p.minimum);
    // kWornPenOffset: at proximity-in the pen's resting pressure is its zero; it only falls.
    const int above_min = raw - p.minimum;
    if (!was_in_proximity_) pressure_offset_ = above_min < 0.2 * range ? std::max(0, above_min) : 0;
    else if (above_min < pressure_offset_) pressure_offset_ = std::max(0, above_min);
    const double t = (above_min - pressure_offset_) / (range - pressure_offset_);
    s.pressure = std::clamp(t, 0.0, 1.0);
    // kContactFromPressure, with hysteresis.
    if (!contact_ && s.pressure > 0.02) contact_ = true;
    else if (contact_ && s.pressure < 0.01) contact_ = false;
  } else {
    s.pressure = 0;
  }
  s.tilt_x_deg = to_degrees(ABS_TILT_X, abs_[ABS_TILT_X]);
  s.tilt_y_deg = to_degrees(ABS_TILT_Y, abs_[ABS_TILT_Y]);
  s.distance = abs_[ABS_DISTANCE];
  s.serial = serial_;
  s.contact = has_pressure ? contact_ : key_[BTN_TOUCH];
  s.buttons = pen_buttons(s.contact, key_[BTN_STYLUS], key_[BTN_STYLUS2], key_[BTN_STYLUS3]);
  if (!s.in_proximity) s.contact = false, contact_ = false, s.buttons = 0;
  return s;
}

std::optional<PenSample> EvdevPenDecoder::expire(std::int64_t now_us) {
  if (sends_proximity_out_ || !was_in_proximity_ || expired_) return std::nullopt;
  if (now_us - last_frame_us_ <= kProximityTimeoutUs) return std::nullopt;
  expired_ = true;
  was_in_proximity_ = false;
  contact_ = false;
  PenSample s;
  s.time_us = last_frame_us_ + kProximityTimeoutUs;
  s.serial = serial_;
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
    last_frame_us_ = ev.time_us;
    expired_ = false;  // a frame after a timeout brings the tool back into proximity
    PenSample s = make_sample(ev.time_us);
    bool report = s.in_proximity || was_in_proximity_;
    was_in_proximity_ = s.in_proximity;
    if (!report) return std::nullopt;
    return s;
  }
  if (dropping_) return std::nullopt;
  frame_has_events_ = true;
  if (ev.type == EV_ABS && ev.code < abs_.size()) abs_[ev.code] = ev.value;
  else if (ev.type == EV_KEY && ev.code < key_.size()) {
    if (ev.value == 0 && key_[ev.code] && ev.code >= BTN_TOOL_PEN && ev.code <= BTN_TOOL_LENS)
      sends_proximity_out_ = true;  // kMissingProximityOut does not apply to this device
    key_[ev.code] = ev.value != 0;
  }
  else if (ev.type == EV_MSC && ev.code == MSC_SERIAL) serial_ = static_cast<std::uint32_t>(ev.value);  // kSignedSerial
  return std::nullopt;
}

}  // namespace hexpen::input
