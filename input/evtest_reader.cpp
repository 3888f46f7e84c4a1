#include "input/evtest_reader.hpp"
#include "input/recording_file.hpp"
#include "input/timestamp.hpp"

#include <linux/input-event-codes.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>

namespace hexpen::input {
namespace {

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw RecordingError(source + ":" + std::to_string(line) + ": " + what);
}

long long to_int(const std::string& text, int base, const std::string& source, int line) {
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(text.c_str(), &end, base);
  if (errno != 0 || end == text.c_str() || *end != '\0') fail(source, line, "not a number: '" + text + "'");
  return v;
}

std::int64_t to_time_us(const std::string& sec, const std::string& usec, const std::string& source, int line) {
  if (usec.size() > 6) fail(source, line, "bad timestamp");
  std::string padded = usec;
  padded.resize(6, '0');
  const auto t = timestamp_us(to_int(sec, 10, source, line), to_int(padded, 10, source, line));
  if (!t) fail(source, line, "timestamp out of range");
  return *t;
}

}  // namespace

EvdevRecording read_evtest(std::istream& in, const std::string& source) {
  static const std::regex kEvent(
      R"re(^Event: time (\d+)\.(\d+), type (\d+) \([^)]*\), code (\d+) \([^)]*\), value (-?\d+)\s*$)re");
  static const std::regex kSync(R"re(^Event: time (\d+)\.(\d+), -+ ?(SYN_REPORT|Report Sync|SYN_DROPPED|Config Sync)?.*$)re");
  static const std::regex kId(R"re(^Input device ID: bus 0x([0-9a-fA-F]+) vendor 0x([0-9a-fA-F]+) product 0x([0-9a-fA-F]+) version 0x([0-9a-fA-F]+))re");
  static const std::regex kName(R"re(^Input device name: "(.*)"\s*$)re");
  static const std::regex kType(R"re(^\s+Event type (\d+) )re");
  static const std::regex kCode(R"re(^\s+Event code (\d+) )re");
  static const std::regex kAbsValue(R"re(^\s+(Value|Min|Max|Fuzz|Flat|Resolution)\s+(-?\d+)\s*$)re");

  EvdevRecording rec;
  int type = -1, code = -1;
  int line_no = 0;
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("Event:", 0) == 0) {
      if (std::regex_match(line, m, kEvent)) {
        auto t = to_int(m[3], 10, source, line_no), c = to_int(m[4], 10, source, line_no);
        auto v = to_int(m[5], 10, source, line_no);
        if (t > EV_MAX || c > KEY_MAX || v < INT32_MIN || v > INT32_MAX)
          fail(source, line_no, "event type, code or value out of range");
        rec.events.push_back({to_time_us(m[1], m[2], source, line_no), static_cast<std::uint16_t>(t),
                              static_cast<std::uint16_t>(c), static_cast<std::int32_t>(v)});
        if (t == EV_KEY) rec.device.keys.insert(static_cast<std::uint16_t>(c));
      } else if (std::regex_match(line, m, kSync)) {
        std::uint16_t sync = m[3] == "SYN_DROPPED" ? SYN_DROPPED : m[3] == "Config Sync" ? SYN_CONFIG : SYN_REPORT;
        rec.events.push_back({to_time_us(m[1], m[2], source, line_no), EV_SYN, sync, 0});
      } else {
        fail(source, line_no, "not an evtest event line");
      }
    } else if (std::regex_search(line, m, kId)) {
      rec.device.bustype = static_cast<std::uint16_t>(to_int(m[1], 16, source, line_no));
      rec.device.vendor = static_cast<std::uint16_t>(to_int(m[2], 16, source, line_no));
      rec.device.product = static_cast<std::uint16_t>(to_int(m[3], 16, source, line_no));
      rec.device.version = static_cast<std::uint16_t>(to_int(m[4], 16, source, line_no));
    } else if (std::regex_match(line, m, kName)) {
      rec.device.name = m[1];
    } else if (std::regex_search(line, m, kType)) {
      type = static_cast<int>(to_int(m[1], 10, source, line_no));
      code = -1;
    } else if (std::regex_search(line, m, kCode)) {
      code = static_cast<int>(to_int(m[1], 10, source, line_no));
      if (code < 0 || code > KEY_MAX) fail(source, line_no, "event code out of range");
      if (type == EV_KEY) rec.device.keys.insert(static_cast<std::uint16_t>(code));
      if (type == EV_ABS) rec.device.abs[static_cast<std::uint16_t>(code)] = {};
    } else if (std::regex_match(line, m, kAbsValue) && type == EV_ABS && code >= 0) {
      auto v = to_int(m[2], 10, source, line_no);
      if (v < INT32_MIN || v > INT32_MAX) fail(source, line_no, "value out of range");
      AbsInfo& info = rec.device.abs[static_cast<std::uint16_t>(code)];
      const std::string key = m[1];
      if (key == "Min") info.minimum = static_cast<int>(v);
      else if (key == "Max") info.maximum = static_cast<int>(v);
      else if (key == "Fuzz") info.fuzz = static_cast<int>(v);
      else if (key == "Flat") info.flat = static_cast<int>(v);
      else if (key == "Resolution") info.resolution = static_cast<int>(v);
    }
  }
  if (in.bad()) throw RecordingError(source + ": read error");
  return rec;
}

EvdevRecording read_evtest_file(const std::string& path) {
  std::ifstream in = open_recording(path);
  return read_evtest(in, path);
}

}  // namespace hexpen::input
