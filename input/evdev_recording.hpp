#pragma once
// An evdev device description and its event stream, as a recording or a live device gives them.
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace hexpen::input {

struct AbsInfo {
  int minimum = 0, maximum = 0, fuzz = 0, flat = 0;
  int resolution = 0;  // units per mm (ABS_X/Y/Z) or per radian (ABS_TILT_*); 0 when unknown
};

struct EvdevDevice {
  std::string name;
  std::uint16_t bustype = 0, vendor = 0, product = 0, version = 0;
  std::map<std::uint16_t, AbsInfo> abs;       // by ABS_* code
  std::set<std::uint16_t> keys;                // EV_KEY codes the device declares
  bool has_abs(std::uint16_t code) const { return abs.count(code) != 0; }
  bool has_key(std::uint16_t code) const { return keys.count(code) != 0; }
};

struct EvdevEvent {
  std::int64_t time_us = 0;
  std::uint16_t type = 0, code = 0;
  std::int32_t value = 0;
};

struct EvdevRecording {
  EvdevDevice device;
  std::vector<EvdevEvent> events;
};

// A recording that cannot be read: the message names the file and line at fault.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hexpen::input
