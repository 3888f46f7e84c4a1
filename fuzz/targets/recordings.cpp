// The recording readers, each followed by the decoders and stroke builder they feed.
#include <sstream>
#include <string>

#include "fuzz/targets.hpp"
#include "input/evdev_pen_decoder.hpp"
#include "input/evemu_reader.hpp"
#include "input/evtest_reader.hpp"
#include "input/hid_recording.hpp"
#include "input/libinput_record_reader.hpp"
#include "input/pen_report_decoder.hpp"
#include "input/stroke.hpp"

namespace hexpen::fuzz {
namespace {

std::istringstream text(const std::uint8_t* data, std::size_t size) {
  return std::istringstream(std::string(reinterpret_cast<const char*>(data), size));
}

void decode(const input::EvdevRecording& rec) {
  input::EvdevPenDecoder decoder(rec.device);
  input::StrokeBuilder strokes;
  for (const auto& e : rec.events) {
    if (auto s = decoder.expire(e.time_us)) strokes.feed(*s);
    if (auto s = decoder.feed(e)) strokes.feed(*s);
  }
  strokes.finish();
}

}  // namespace

int evemu(const std::uint8_t* data, std::size_t size) {
  auto in = text(data, size);
  try {
    decode(input::read_evemu(in, "fuzz"));
  } catch (const input::RecordingError&) {
  }
  return 0;
}

int libinput_record(const std::uint8_t* data, std::size_t size) {
  auto in = text(data, size);
  try {
    for (const auto& rec : input::read_libinput_record(in, "fuzz")) decode(rec);
  } catch (const input::RecordingError&) {
  }
  return 0;
}

int evtest(const std::uint8_t* data, std::size_t size) {
  auto in = text(data, size);
  try {
    decode(input::read_evtest(in, "fuzz"));
  } catch (const input::RecordingError&) {
  }
  return 0;
}

int hid_recorder(const std::uint8_t* data, std::size_t size) {
  auto in = text(data, size);
  try {
    const auto rec = input::read_hid_recording(in, "fuzz");
    std::vector<std::unique_ptr<input::PenReportDecoder>> decoders;
    for (const auto& d : rec.devices) {
      try {
        decoders.push_back(input::make_pen_report_decoder(d.vendor, d.product, d.report_descriptor, "fuzz"));
      } catch (const input::RecordingError&) {
        decoders.push_back(nullptr);
      }
    }
    input::StrokeBuilder strokes;
    for (const auto& r : rec.reports)
      if (r.device >= 0 && std::size_t(r.device) < decoders.size() && decoders[r.device])
        if (auto s = decoders[r.device]->decode(r.bytes, r.time_us)) strokes.feed(*s);
    strokes.finish();
  } catch (const input::RecordingError&) {
  }
  return 0;
}

}  // namespace hexpen::fuzz
