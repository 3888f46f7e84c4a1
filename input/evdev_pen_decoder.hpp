#pragma once
// Assembles evdev events into PenSamples, one per SYN_REPORT frame, the way the kernel's
// tablet drivers emit them: only changed axes arrive, so the decoder keeps the last value of
// every axis and key, and SYN_DROPPED discards events up to the next SYN_REPORT.
//
// Quirks, each named and tested (as libinput's tablet code handles them):
//   kContactFromPressure   with a pressure axis, contact comes from pressure with hysteresis
//                          (down above 2 %, up below 1 % of the range above the pen's offset),
//                          not from BTN_TOUCH, which some pens send early or late.
//   kWornPenOffset         a worn pen whose pressure never returns to 0: the lowest pressure
//                          seen in proximity (below 20 % of the range) is the pen's zero.
//   kMissingProximityOut   a device that never releases its tool key: 50 ms without a frame
//                          ends proximity (expire()), until the device shows it sends
//                          proximity-out itself.
//   kPenAndEraser          a frame with both BTN_TOOL_PEN and BTN_TOOL_RUBBER is the eraser.
//   kMissingToolPen        a device with no BTN_TOOL_* key at all (some serial and I2C pens)
//                          has a pen in proximity while frames arrive; kMissingProximityOut
//                          ends it.
//   kSignedSerial          MSC_SERIAL is 32 bits the kernel passes as a signed int (older
//                          kernels print it negative): it is read as unsigned.
//   kTiltUnits             tilt with a resolution is in units per radian; without one the
//                          Wacom convention of degrees holds.
#include <array>
#include <cstdint>
#include <optional>

#include "input/evdev_recording.hpp"
#include "input/pen_sample.hpp"

namespace hexpen::input {

class EvdevPenDecoder {
 public:
  explicit EvdevPenDecoder(const EvdevDevice& device);

  // Feeds one event; returns a sample when it closes a frame in which a tool is in proximity
  // or has just left it (that last sample has in_proximity == false).
  std::optional<PenSample> feed(const EvdevEvent& event);

  // kMissingProximityOut: call before feeding an event stamped `now_us` (or on a read timeout);
  // returns the proximity-out sample when the tool has been silent too long.
  std::optional<PenSample> expire(std::int64_t now_us);
  static constexpr std::int64_t kProximityTimeoutUs = 50000;

  std::uint64_t frames() const { return frames_; }

 private:
  PenSample make_sample(std::int64_t time_us);
  double to_mm(std::uint16_t code, int value) const;
  double to_degrees(std::uint16_t code, int value) const;

  EvdevDevice device_;
  std::array<int, 0x40> abs_{};       // last value of each ABS_* code
  std::array<bool, 0x300> key_{};     // last state of each key code
  std::uint64_t serial_ = 0;
  bool dropping_ = false;
  bool was_in_proximity_ = false;
  bool frame_has_events_ = false;
  std::uint64_t frames_ = 0;
  // Quirk state.
  bool contact_ = false;
  int pressure_offset_ = 0;            // kWornPenOffset, raw units
  std::int64_t last_frame_us_ = 0;
  bool expired_ = false;               // proximity ended by timeout; the tool key is still down
  bool sends_proximity_out_ = false;   // seen a real tool-key release
  bool missing_tool_keys_ = false;     // kMissingToolPen
};

}  // namespace hexpen::input
