#pragma once
// hid-tools' `hid-recorder` text: per device a report descriptor (R:), name (N:), physical path
// (P:) and bus/vendor/product (I:); then input reports (E: sec.usec len bytes...), with D: lines
// choosing the device the following lines belong to.
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "input/evdev_recording.hpp"  // RecordingError

namespace hexpen::input {

struct HidDevice {
  int index = 0;  // the D: number
  std::string name, phys;
  std::uint32_t bus = 0;
  std::uint16_t vendor = 0, product = 0;
  std::vector<std::uint8_t> report_descriptor;
};

struct HidReport {
  int device = 0;  // position in HidRecording::devices
  std::int64_t time_us = 0;
  std::vector<std::uint8_t> bytes;  // report ID first when the device uses report IDs
};

struct HidRecording {
  std::vector<HidDevice> devices;
  std::vector<HidReport> reports;
};

HidRecording read_hid_recording(std::istream& in, const std::string& source_name);
HidRecording read_hid_recording_file(const std::string& path);

}  // namespace hexpen::input
