#include "input/replay_summary.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <linux/input-event-codes.h>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "input/evdev_pen_decoder.hpp"
#include "input/evemu_reader.hpp"
#include "input/evtest_reader.hpp"
#include "input/libinput_record_reader.hpp"
#include "input/hid_recording.hpp"
#include "input/pen_report_decoder.hpp"

namespace hexpen::input {

void DeviceReplaySummary::count(const PenSample& s, std::int64_t raw_pressure, bool keep) {
  ++frames;
  if (s.in_proximity && !was_in_proximity_) ++proximity_in;
  was_in_proximity_ = s.in_proximity;
  // Raw, not normalised: excerpts without axis ranges still count.
  if (s.in_proximity && raw_pressure > 0) ++pressure_frames;
  if (s.in_proximity) {
    max_pressure_raw = std::max<std::int64_t>(max_pressure_raw, raw_pressure);
    tools.insert(std::string(tool_name(s.tool)));
  }
  if (keep) samples.push_back(s);
  if (auto done = strokes_builder_.feed(s)) {
    ++strokes;
    if (keep) stroke_list.push_back(std::move(*done));
  }
}

void DeviceReplaySummary::end_of_stream(bool keep) {
  if (auto done = strokes_builder_.finish()) {
    ++strokes;
    if (keep) stroke_list.push_back(std::move(*done));
  }
}

RecordingFormat parse_recording_format(const std::string& name) {
  if (name == "auto") return RecordingFormat::Auto;
  if (name == "evemu") return RecordingFormat::Evemu;
  if (name == "libinput-record") return RecordingFormat::LibinputRecord;
  if (name == "evtest") return RecordingFormat::Evtest;
  if (name == "hid-recorder") return RecordingFormat::HidRecorder;
  throw std::invalid_argument("unknown recording format '" + name + "'");
}

std::pair<double, double> evdev_area_mm(const EvdevDevice& device) {
  auto size = [&](int code) {
    if (!device.has_abs(code) || device.abs.at(code).resolution <= 0) return 0.0;
    const auto& a = device.abs.at(code);
    return double(a.maximum - a.minimum) / a.resolution;
  };
  return {size(ABS_X), size(ABS_Y)};
}

namespace {

RecordingFormat sniff(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RecordingError(path + ": cannot open: " + std::strerror(errno));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# EVEMU", 0) == 0) return RecordingFormat::Evemu;
    // "E: sec.usec type code value" (evemu) against "E: sec.usec len bytes..." (hid-recorder).
    if (line.rfind("E: ", 0) == 0) {
      auto hash = line.find('#');
      std::string body = line.substr(0, hash);
      while (!body.empty() && body.back() == ' ') body.pop_back();
      return std::count(body.begin(), body.end(), ' ') == 4 ? RecordingFormat::Evemu
                                                             : RecordingFormat::HidRecorder;
    }
    if (line.rfind("version:", 0) == 0 || line.rfind("devices:", 0) == 0) return RecordingFormat::LibinputRecord;
    if (line.rfind("Input driver version", 0) == 0 || line.rfind("Event: time", 0) == 0 ||
        line.rfind("Input device ID:", 0) == 0)
      return RecordingFormat::Evtest;
    if (line.rfind("R: ", 0) == 0 || line.rfind("D: ", 0) == 0) return RecordingFormat::HidRecorder;
    if (line.rfind("A: ", 0) == 0 || line.rfind("B: ", 0) == 0) return RecordingFormat::Evemu;
  }
  throw RecordingError(path + ": cannot tell the recording's format (use --format)");
}

DeviceReplaySummary replay_evdev(const EvdevRecording& rec, bool keep) {
  DeviceReplaySummary d;
  d.name = rec.device.name;
  d.protocol = "evdev";
  d.vendor = rec.device.vendor;
  d.product = rec.device.product;
  d.tilt = rec.device.has_abs(ABS_TILT_X) || rec.device.has_abs(ABS_TILT_Y);
  std::tie(d.width_mm, d.height_mm) = evdev_area_mm(rec.device);
  for (const auto& e : rec.events)
    if (e.type == EV_ABS && (e.code == ABS_TILT_X || e.code == ABS_TILT_Y)) d.tilt = true;
  EvdevPenDecoder decoder(rec.device);
  std::int32_t pressure = 0;
  for (const auto& e : rec.events) {
    ++d.events;
    if (auto out = decoder.expire(e.time_us)) d.count(*out, 0, keep);  // kMissingProximityOut
    if (e.type == EV_ABS && e.code == ABS_PRESSURE) pressure = e.value;
    if (auto s = decoder.feed(e)) d.count(*s, pressure, keep);
  }
  d.frames = decoder.frames();  // every SYN_REPORT frame, not only the pen samples counted
  d.end_of_stream(keep);
  return d;
}

std::vector<DeviceReplaySummary> replay_hid(const HidRecording& rec, const std::string& path, bool keep) {
  std::vector<DeviceReplaySummary> out(rec.devices.size());
  std::vector<std::unique_ptr<PenReportDecoder>> decoders(rec.devices.size());
  for (std::size_t i = 0; i < rec.devices.size(); ++i) {
    const auto& dev = rec.devices[i];
    out[i].name = dev.name;
    out[i].vendor = dev.vendor;
    out[i].product = dev.product;
    decoders[i] = make_pen_report_decoder(dev.vendor, dev.product, dev.report_descriptor,
                                          path + " device " + std::to_string(dev.index));
    out[i].decoded = decoders[i] != nullptr;
    out[i].tilt = decoders[i] && decoders[i]->has_tilt();
    if (decoders[i]) out[i].protocol = decoders[i]->protocol();
  }
  for (const auto& r : rec.reports) {
    auto& d = out[r.device];
    ++d.events;
    if (!decoders[r.device]) continue;
    if (auto s = decoders[r.device]->decode(r.bytes, r.time_us))
      d.count(*s, decoders[r.device]->last_raw_pressure(), keep);  // counts it as a pen frame
  }
  for (auto& d : out) d.end_of_stream(keep);
  return out;
}

}  // namespace

ReplayResult replay_recording(const std::string& path, RecordingFormat format, bool keep) {
  if (format == RecordingFormat::Auto) format = sniff(path);
  ReplayResult result;
  switch (format) {
    case RecordingFormat::Evemu:
      result.format = "evemu";
      result.devices.push_back(replay_evdev(read_evemu_file(path), keep));
      break;
    case RecordingFormat::HidRecorder:
      result.format = "hid-recorder";
      result.devices = replay_hid(read_hid_recording_file(path), path, keep);
      break;
    case RecordingFormat::Evtest:
      result.format = "evtest";
      result.devices.push_back(replay_evdev(read_evtest_file(path), keep));
      break;
    case RecordingFormat::LibinputRecord:
      result.format = "libinput-record";
      for (const auto& rec : read_libinput_record_file(path)) result.devices.push_back(replay_evdev(rec, keep));
      break;
    case RecordingFormat::Auto:
      break;
  }
  return result;
}

}  // namespace hexpen::input
