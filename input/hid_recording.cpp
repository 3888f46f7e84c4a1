#include "input/hid_recording.hpp"
#include "input/recording_file.hpp"
#include "input/timestamp.hpp"

#include <cerrno>
#include <charconv>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

namespace hexpen::input {
namespace {

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw RecordingError(source + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> w;
  std::istringstream ss(text);
  for (std::string s; ss >> s;) w.push_back(s);
  return w;
}

unsigned long parse_unsigned(const std::string& word, int base, const std::string& source, int line) {
  unsigned long v = 0;
  auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), v, base);
  if (ec != std::errc() || ptr != word.data() + word.size() || word.empty())
    fail(source, line, "not a number: '" + word + "'");
  return v;
}

// "len b0 b1 ...": the length must match the bytes given.
std::vector<std::uint8_t> parse_bytes(const std::vector<std::string>& w, std::size_t first,
                                      const std::string& source, int line) {
  if (w.size() <= first) fail(source, line, "missing byte count");
  unsigned long n = parse_unsigned(w[first], 10, source, line);
  if (n != w.size() - first - 1)
    fail(source, line, "says " + std::to_string(n) + " bytes but has " + std::to_string(w.size() - first - 1));
  std::vector<std::uint8_t> bytes;
  bytes.reserve(n);
  for (std::size_t i = first + 1; i < w.size(); ++i) {
    unsigned long b = parse_unsigned(w[i], 16, source, line);
    if (b > 0xff) fail(source, line, "byte out of range: '" + w[i] + "'");
    bytes.push_back(static_cast<std::uint8_t>(b));
  }
  return bytes;
}

std::int64_t parse_time(const std::string& word, const std::string& source, int line) {
  auto dot = word.find('.');
  if (dot == std::string::npos || dot + 1 >= word.size() || word.size() - dot - 1 > 6)
    fail(source, line, "bad timestamp '" + word + "'");
  std::string usec = word.substr(dot + 1);
  usec.resize(6, '0');
  const auto sec = parse_unsigned(word.substr(0, dot), 10, source, line);
  const auto t = sec > std::uint64_t(std::numeric_limits<long long>::max())
                     ? std::nullopt
                     : timestamp_us(static_cast<long long>(sec), static_cast<long long>(parse_unsigned(usec, 10, source, line)));
  if (!t) fail(source, line, "timestamp out of range '" + word + "'");
  return *t;
}

}  // namespace

HidRecording read_hid_recording(std::istream& in, const std::string& source) {
  HidRecording rec;
  int current = -1;  // position in rec.devices
  auto select = [&](int index) {
    for (std::size_t i = 0; i < rec.devices.size(); ++i)
      if (rec.devices[i].index == index) return current = static_cast<int>(i);
    rec.devices.push_back({});
    rec.devices.back().index = index;
    return current = static_cast<int>(rec.devices.size() - 1);
  };
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // Comments, and indented lines that continue a comment (hid-tools' test instructions).
    if (line.empty() || line[0] == '#' || line[0] == ' ' || line[0] == '\t') continue;
    if (line.size() < 2 || line[1] != ':') fail(source, line_no, "expected 'X: ...'");
    const std::string body = line.size() > 2 ? line.substr(2) : "";
    auto w = words_of(body);
    if (line[0] != 'D' && current < 0) select(0);  // single-device files may omit D:
    switch (line[0]) {
      case 'D':
        if (w.size() != 1) fail(source, line_no, "D: needs a device number");
        select(static_cast<int>(parse_unsigned(w[0], 10, source, line_no)));
        break;
      case 'R':
        rec.devices[current].report_descriptor = parse_bytes(w, 0, source, line_no);
        break;
      case 'N':
        rec.devices[current].name = body.substr(std::min(body.size(), body.find_first_not_of(' ')));
        break;
      case 'P':
        rec.devices[current].phys = w.empty() ? "" : w[0];
        break;
      case 'I':
        if (w.size() != 3) fail(source, line_no, "I: needs bus vendor product");
        rec.devices[current].bus = static_cast<std::uint32_t>(parse_unsigned(w[0], 16, source, line_no));
        rec.devices[current].vendor = static_cast<std::uint16_t>(parse_unsigned(w[1], 16, source, line_no));
        rec.devices[current].product = static_cast<std::uint16_t>(parse_unsigned(w[2], 16, source, line_no));
        break;
      case 'E': {
        if (w.size() < 2) fail(source, line_no, "E: needs time and length");
        HidReport r;
        r.device = current;
        r.time_us = parse_time(w[0], source, line_no);
        r.bytes = parse_bytes(w, 1, source, line_no);
        rec.reports.push_back(std::move(r));
        break;
      }
      default:
        fail(source, line_no, std::string("unknown line kind '") + line[0] + ":'");
    }
  }
  if (in.bad()) throw RecordingError(source + ": read error");
  return rec;
}

HidRecording read_hid_recording_file(const std::string& path) {
  std::ifstream in = open_recording(path);
  return read_hid_recording(in, path);
}

}  // namespace hexpen::input
