#pragma once
// What a recording holds, per device, as `hexpen replay` reports it: the counts an independent
// decoder can check (proximity-ins, frames with pressure, strokes).
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "input/evdev_recording.hpp"
#include "input/pen_sample.hpp"
#include "input/stroke.hpp"

namespace hexpen::input {

struct DeviceReplaySummary {
  std::string name;
  std::uint16_t vendor = 0, product = 0;
  std::uint64_t events = 0;           // evdev events, or HID reports
  std::uint64_t frames = 0;           // pen frames: SYN_REPORT frames or decoded pen reports
  std::uint64_t proximity_in = 0;
  std::uint64_t strokes = 0;
  std::uint64_t pressure_frames = 0;  // frames in proximity with pressure > 0
  std::int64_t max_pressure_raw = 0;
  std::set<std::string> tools;
  bool tilt = false;                  // the device reports tilt
  bool decoded = true;                // false: no decoder knows this device's reports
  std::string protocol;               // the decoder that read it: "evdev", "hid-generic", ...
  double width_mm = 0, height_mm = 0; // the active area, where the device gives its resolution
  std::vector<PenSample> samples;     // kept when asked for
  std::vector<Stroke> stroke_list;

  // Counts one decoded pen sample (and its raw pressure).
  void count(const PenSample& s, std::int64_t raw_pressure, bool keep);
  void end_of_stream(bool keep);

 private:
  bool was_in_proximity_ = false;
  StrokeBuilder strokes_builder_;
};

// An evdev device's active area in mm from its ABS_X/ABS_Y ranges and resolutions (zeros for
// an axis without a resolution).
std::pair<double, double> evdev_area_mm(const EvdevDevice& device);

enum class RecordingFormat { Auto, Evemu, LibinputRecord, Evtest, HidRecorder };

// Reads and decodes a recording of any supported format. Throws RecordingError naming the file
// and line; "auto" decides from the first lines. `keep_samples` keeps samples and strokes.
struct ReplayResult {
  std::string format;  // "evemu", "hid-recorder", ...
  std::vector<DeviceReplaySummary> devices;
};
ReplayResult replay_recording(const std::string& path, RecordingFormat format, bool keep_samples);
RecordingFormat parse_recording_format(const std::string& name);  // throws std::invalid_argument

}  // namespace hexpen::input
