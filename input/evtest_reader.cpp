#include "input/evtest_reader.hpp"
#include "input/recording_file.hpp"
#include "input/timestamp.hpp"

#include <linux/input-event-codes.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string_view>

namespace hexpen::input {
namespace {

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw RecordingError(source + ":" + std::to_string(line) + ": " + what);
}

// A left-to-right scanner over one line of evtest's output. (Hand-written rather than
// std::regex: a log has one line per event, and regex matching was most of the reading time.)
class Scan {
 public:
  explicit Scan(std::string_view s) : s_(s) {}
  bool literal(std::string_view word) {
    if (s_.substr(0, word.size()) != word) return false;
    s_.remove_prefix(word.size());
    return true;
  }
  bool spaces() {  // one or more
    std::size_t n = 0;
    while (n < s_.size() && std::isspace(static_cast<unsigned char>(s_[n]))) ++n;
    s_.remove_prefix(n);
    return n > 0;
  }
  // A run of digits (hex digits when `hex`), with a leading '-' when `sign`.
  bool number(std::string& out, bool hex = false, bool sign = false) {
    std::size_t n = sign && !s_.empty() && s_[0] == '-' ? 1 : 0;
    const std::size_t first = n;
    while (n < s_.size() && (hex ? std::isxdigit(static_cast<unsigned char>(s_[n])) : std::isdigit(static_cast<unsigned char>(s_[n])))) ++n;
    if (n == first) return false;
    out.assign(s_.substr(0, n));
    s_.remove_prefix(n);
    return true;
  }
  // "(...)" with no ')' inside.
  bool parenthesised() {
    if (s_.empty() || s_[0] != '(') return false;
    const auto close = s_.find(')');
    if (close == std::string_view::npos) return false;
    s_.remove_prefix(close + 1);
    return true;
  }
  bool only_spaces_left() const {
    for (char c : s_)
      if (!std::isspace(static_cast<unsigned char>(c))) return false;
    return true;
  }
  std::string_view rest() const { return s_; }

 private:
  std::string_view s_;
};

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

// "Event: time S.U, type T (NAME), code C (NAME), value V" or "Event: time S.U, ---- SYN_... ----".
void read_event_line(std::string_view line, EvdevRecording& rec, const std::string& source, int line_no) {
  Scan s(line);
  std::string sec, usec, type, code, value;
  if (!(s.literal("Event: time ") && s.number(sec) && s.literal(".") && s.number(usec) && s.literal(", ")))
    fail(source, line_no, "not an evtest event line");
  if (s.literal("type ")) {
    if (!(s.number(type) && s.spaces() && s.parenthesised() && s.literal(", code ") && s.number(code) && s.spaces() &&
          s.parenthesised() && s.literal(", value ") && s.number(value, false, true) && s.only_spaces_left()))
      fail(source, line_no, "not an evtest event line");
    const auto t = to_int(type, 10, source, line_no), c = to_int(code, 10, source, line_no);
    const auto v = to_int(value, 10, source, line_no);
    if (t > EV_MAX || c > KEY_MAX || v < INT32_MIN || v > INT32_MAX)
      fail(source, line_no, "event type, code or value out of range");
    rec.events.push_back({to_time_us(sec, usec, source, line_no), static_cast<std::uint16_t>(t),
                          static_cast<std::uint16_t>(c), static_cast<std::int32_t>(v)});
    if (t == EV_KEY) rec.device.keys.insert(static_cast<std::uint16_t>(c));
    return;
  }
  if (!s.literal("-")) fail(source, line_no, "not an evtest event line");
  while (s.literal("-")) {
  }
  s.literal(" ");
  const std::string_view name = s.rest();
  const std::uint16_t sync = name.substr(0, 11) == "SYN_DROPPED" ? SYN_DROPPED
                             : name.substr(0, 11) == "Config Sync" ? SYN_CONFIG
                                                                   : SYN_REPORT;
  rec.events.push_back({to_time_us(sec, usec, source, line_no), EV_SYN, sync, 0});
}

}  // namespace

EvdevRecording read_evtest(std::istream& in, const std::string& source) {
  EvdevRecording rec;
  int type = -1, code = -1;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("Event:", 0) == 0) {
      read_event_line(line, rec, source, line_no);
      continue;
    }
    Scan s(line);
    std::string a, b, c, d;
    if (s.literal("Input device ID: bus 0x")) {
      if (s.number(a, true) && s.literal(" vendor 0x") && s.number(b, true) && s.literal(" product 0x") &&
          s.number(c, true) && s.literal(" version 0x") && s.number(d, true)) {
        rec.device.bustype = static_cast<std::uint16_t>(to_int(a, 16, source, line_no));
        rec.device.vendor = static_cast<std::uint16_t>(to_int(b, 16, source, line_no));
        rec.device.product = static_cast<std::uint16_t>(to_int(c, 16, source, line_no));
        rec.device.version = static_cast<std::uint16_t>(to_int(d, 16, source, line_no));
      }
      continue;
    }
    if (s.literal("Input device name: \"")) {
      std::string_view rest = s.rest();
      while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.back()))) rest.remove_suffix(1);
      if (!rest.empty() && rest.back() == '"') rec.device.name.assign(rest.substr(0, rest.size() - 1));
      continue;
    }
    if (!s.spaces()) continue;  // the capability tree is indented
    if (s.literal("Event type ")) {
      if (s.number(a) && s.literal(" ")) type = static_cast<int>(to_int(a, 10, source, line_no)), code = -1;
      continue;
    }
    if (s.literal("Event code ")) {
      if (!(s.number(a) && s.literal(" "))) continue;
      code = static_cast<int>(to_int(a, 10, source, line_no));
      if (code < 0 || code > KEY_MAX) fail(source, line_no, "event code out of range");
      if (type == EV_KEY) rec.device.keys.insert(static_cast<std::uint16_t>(code));
      if (type == EV_ABS) rec.device.abs[static_cast<std::uint16_t>(code)] = {};
      continue;
    }
    if (type != EV_ABS || code < 0) continue;
    for (const char* key : {"Value", "Min", "Max", "Fuzz", "Flat", "Resolution"}) {
      Scan k = s;
      if (!(k.literal(key) && k.spaces() && k.number(a, false, true) && k.only_spaces_left())) continue;
      const auto v = to_int(a, 10, source, line_no);
      if (v < INT32_MIN || v > INT32_MAX) fail(source, line_no, "value out of range");
      AbsInfo& info = rec.device.abs[static_cast<std::uint16_t>(code)];
      const std::string_view name = key;
      if (name == "Min") info.minimum = static_cast<int>(v);
      else if (name == "Max") info.maximum = static_cast<int>(v);
      else if (name == "Fuzz") info.fuzz = static_cast<int>(v);
      else if (name == "Flat") info.flat = static_cast<int>(v);
      else if (name == "Resolution") info.resolution = static_cast<int>(v);
      break;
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
