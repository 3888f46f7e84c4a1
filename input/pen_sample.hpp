#pragma once
// One pen report in device-independent units: what every input source produces.
#include <cstdint>
#include <string_view>

namespace hexpen::input {

enum class Tool : std::uint8_t { None, Pen, Eraser, Brush, Pencil, Airbrush, Mouse, Lens, Finger };

std::string_view tool_name(Tool tool);

// Bit flags of PenSample::buttons.
enum Button : std::uint32_t {
  kTip = 1u << 0,
  kBarrel1 = 1u << 1,
  kBarrel2 = 1u << 2,
  kBarrel3 = 1u << 3,
};

constexpr std::uint32_t pen_buttons(bool tip, bool barrel1, bool barrel2, bool barrel3 = false) {
  return (tip ? kTip : 0u) | (barrel1 ? kBarrel1 : 0u) | (barrel2 ? kBarrel2 : 0u) | (barrel3 ? kBarrel3 : 0u);
}

struct PenSample {
  std::int64_t time_us = 0;   // from the device's or the recording's clock
  double x_mm = 0, y_mm = 0;  // tablet space, origin at the axis minimum
  double pressure = 0;        // 0..1 of the device's range
  double tilt_x_deg = 0, tilt_y_deg = 0;
  double distance = 0;        // raw hover distance (devices give no unit)
  Tool tool = Tool::None;
  std::uint64_t serial = 0;   // tool serial where the device reports one
  std::uint32_t buttons = 0;  // Button flags
  bool in_proximity = false;
  bool contact = false;       // tip on the surface
};

}  // namespace hexpen::input
