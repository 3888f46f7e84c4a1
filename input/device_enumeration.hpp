#pragma once
// Finds the pen tablets attached now: evdev nodes through libudev (checked by capability with
// libevdev), and hidraw nodes of tablet vendors through hidapi (with their report descriptors
// from sysfs, as hidapi 0.13 cannot read them).
#include <cstdint>
#include <string>
#include <vector>

#include "input/evdev_recording.hpp"

namespace hexpen::input {

struct DetectedTablet {
  std::string kind;   // "evdev" or "hidraw"
  std::string path;   // /dev/input/eventN or /dev/hidrawN
  std::string name;
  std::uint16_t vendor = 0, product = 0;
  EvdevDevice evdev;  // axes and keys (evdev only)
  std::size_t report_descriptor_bytes = 0;  // hidraw only
  std::string problem;  // why it could not be opened, if it could not
};

std::vector<DetectedTablet> find_tablets();

// The report descriptor of a hidraw node from /sys/class/hidraw/hidrawN/device/report_descriptor.
std::vector<std::uint8_t> read_hidraw_report_descriptor(const std::string& hidraw_path);

}  // namespace hexpen::input
