#pragma once
// Assembles evdev events into PenSamples, one per SYN_REPORT frame, the way the kernel's
// tablet drivers emit them: only changed axes arrive, so the decoder keeps the last value of
// every axis and key, and SYN_DROPPED discards events up to the next SYN_REPORT.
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

  // True while the stream is between a SYN_DROPPED and the SYN_REPORT that ends it.
  bool dropping() const { return dropping_; }
  std::uint64_t frames() const { return frames_; }

 private:
  PenSample make_sample(std::int64_t time_us) const;
  double to_mm(std::uint16_t code, int value) const;
  double to_degrees(std::uint16_t code, int value) const;
  double normalised(std::uint16_t code, int value) const;

  EvdevDevice device_;
  std::array<int, 0x40> abs_{};       // last value of each ABS_* code
  std::array<bool, 0x300> key_{};     // last state of each key code
  std::uint64_t serial_ = 0;
  bool dropping_ = false;
  bool was_in_proximity_ = false;
  bool frame_has_events_ = false;
  std::uint64_t frames_ = 0;
};

}  // namespace hexpen::input
