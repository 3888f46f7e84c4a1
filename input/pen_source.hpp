#pragma once
// Every stream of PenSamples behind one interface: a live evdev node, a live hidraw node, or a
// recording replayed as fast as possible (tests) or paced by its timestamps (the viewer).
#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "input/pen_sample.hpp"
#include "input/replay_summary.hpp"

namespace hexpen::input {

class PenSource {
 public:
  enum class Status { Samples, Timeout, Ended };  // Ended: unplugged, or the recording is over
  virtual ~PenSource() = default;
  // Appends the samples available within `timeout_ms` (-1 waits).
  virtual Status read(std::vector<PenSample>& out, int timeout_ms) = 0;
  virtual std::string describe() const = 0;
  // The tablet's active area in mm, to map it onto the window; zeros when the device or
  // recording does not give its resolution.
  virtual std::pair<double, double> area_mm() const { return {0, 0}; }
};

// /dev/input/eventN through libevdev and EvdevPenDecoder (with its proximity timeout).
std::unique_ptr<PenSource> open_evdev_source(const std::string& path);

// /dev/hidrawN through hidapi, decoded by make_pen_report_decoder() from the descriptor in
// sysfs. A Wacom tablet that speaks a vendor protocol is switched out of boot-mouse mode first
// (feature report 02 02, as the captures show the kernel doing).
std::unique_ptr<PenSource> open_hidraw_source(const std::string& path);

// A recording's samples for one device of it; `paced` waits between samples as they were
// recorded, otherwise they come all at once.
std::unique_ptr<PenSource> open_recording_source(const std::string& path, RecordingFormat format,
                                                 std::size_t device_index, bool paced);

// The feature report that switches a Wacom tablet from boot-mouse to tablet mode.
std::vector<std::uint8_t> wacom_tablet_mode_report();

}  // namespace hexpen::input
