#include "input/evemu_reader.hpp"
#include "input/recording_file.hpp"
#include "input/timestamp.hpp"

#include <libevdev/libevdev.h>
#include <linux/input-event-codes.h>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace hexpen::input {
namespace {

class LineReader {
 public:
  LineReader(const std::string& source, int line) : source_(source), line_(line) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw RecordingError(source_ + ":" + std::to_string(line_) + ": " + what);
  }

 private:
  const std::string& source_;
  int line_;
};

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream ss(text);
  for (std::string w; ss >> w;) words.push_back(w);
  return words;
}

long long parse_int(const std::string& word, int base, const LineReader& at) {
  long long value = 0;
  const char* first = word.data();
  const char* last = word.data() + word.size();
  if (base == 16 && word.size() > 2 && word[0] == '0' && (word[1] == 'x' || word[1] == 'X'))
    first += 2;
  bool negative = first != last && *first == '-';
  if (negative) ++first;
  auto [ptr, ec] = std::from_chars(first, last, value, base);
  if (ec != std::errc() || ptr != last || first == last) at.fail("not a number: '" + word + "'");
  return negative ? -value : value;
}

std::int32_t parse_i32(const std::string& word, const LineReader& at) {
  long long v = parse_int(word, 10, at);
  if (v < INT32_MIN || v > INT32_MAX) at.fail("value out of range: '" + word + "'");
  return static_cast<std::int32_t>(v);
}

// "sec.usec" with exactly the digits evemu writes; kept as integer microseconds.
std::int64_t parse_time_us(const std::string& word, const LineReader& at) {
  auto dot = word.find('.');
  if (dot == std::string::npos) at.fail("bad timestamp: '" + word + "'");
  std::string usec = word.substr(dot + 1);
  if (usec.empty() || usec.size() > 6) at.fail("bad timestamp: '" + word + "'");
  while (usec.size() < 6) usec += '0';
  long long sec = parse_int(word.substr(0, dot), 10, at);
  long long us = parse_int(usec, 10, at);
  const auto t = timestamp_us(sec, us);
  if (!t) at.fail("timestamp out of range: '" + word + "'");
  return *t;
}

// Older evemu and hand-made excerpts describe axes in comments:
//   "#   ABS_X: Min 200 Max 104280 Fuzz 4 Flat 0 Resolution 200"
bool parse_commented_absinfo(const std::string& line, EvdevDevice& device) {
  auto colon = line.find(':');
  if (colon == std::string::npos) return false;
  auto words = split_words(line.substr(1, colon - 1));
  if (words.size() != 1 || words[0].rfind("ABS_", 0) != 0) return false;
  int code = libevdev_event_code_from_name(EV_ABS, words[0].c_str());
  if (code < 0) return false;
  auto rest = split_words(line.substr(colon + 1));
  AbsInfo info;
  for (std::size_t i = 0; i + 1 < rest.size(); i += 2) {
    int v = std::atoi(rest[i + 1].c_str());
    if (rest[i] == "Min") info.minimum = v;
    else if (rest[i] == "Max") info.maximum = v;
    else if (rest[i] == "Fuzz") info.fuzz = v;
    else if (rest[i] == "Flat") info.flat = v;
    else if (rest[i] == "Resolution") info.resolution = v;
  }
  device.abs[static_cast<std::uint16_t>(code)] = info;
  return true;
}

void parse_comment(const std::string& line, EvdevDevice& device) {
  static const char kName[] = "# Input device name:";
  static const char kId[] = "# Input device ID:";
  if (line.rfind(kName, 0) == 0) {
    auto first = line.find('"'), last = line.rfind('"');
    if (first != std::string::npos && last > first && device.name.empty())
      device.name = line.substr(first + 1, last - first - 1);
  } else if (line.rfind(kId, 0) == 0) {
    auto w = split_words(line.substr(sizeof(kId) - 1));  // bus 0x03 vendor 0x56a product ...
    for (std::size_t i = 0; i + 1 < w.size(); i += 2) {
      auto v = static_cast<std::uint16_t>(std::strtoul(w[i + 1].c_str(), nullptr, 16));
      if (w[i] == "bus") device.bustype = v;
      else if (w[i] == "vendor") device.vendor = v;
      else if (w[i] == "product") device.product = v;
      else if (w[i] == "version") device.version = v;
    }
  } else {
    parse_commented_absinfo(line, device);
  }
}

}  // namespace

EvdevRecording read_evemu(std::istream& in, const std::string& source_name) {
  EvdevRecording rec;
  std::map<int, int> mask_bytes_seen;  // per event type, for continued B: lines
  bool declared_keys = false;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    LineReader at(source_name, line_no);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      parse_comment(line, rec.device);
      continue;
    }
    if (line.size() < 2 || line[1] != ':') at.fail("expected 'X: ...', got '" + line + "'");
    // Inline comments follow the values on E: lines ("E: ... # EV_ABS / ABS_X").
    std::string body = line.substr(2);
    if (auto hash = body.find('#'); hash != std::string::npos) body.resize(hash);
    auto w = split_words(body);
    switch (line[0]) {
      case 'N':
        rec.device.name = line.size() > 3 ? line.substr(3) : "";
        break;
      case 'I': {
        if (w.size() != 4) at.fail("I: needs bus vendor product version");
        rec.device.bustype = static_cast<std::uint16_t>(parse_int(w[0], 16, at));
        rec.device.vendor = static_cast<std::uint16_t>(parse_int(w[1], 16, at));
        rec.device.product = static_cast<std::uint16_t>(parse_int(w[2], 16, at));
        rec.device.version = static_cast<std::uint16_t>(parse_int(w[3], 16, at));
        break;
      }
      case 'P':
      case 'S':  // properties, udev properties in newer evemu: not needed for pens
        break;
      case 'B': {
        if (w.empty()) at.fail("B: without an event type");
        int type = static_cast<int>(parse_int(w[0], 16, at));
        int& offset = mask_bytes_seen[type];
        for (std::size_t i = 1; i < w.size(); ++i, ++offset) {
          auto byte = parse_int(w[i], 16, at);
          if (byte < 0 || byte > 255) at.fail("bitmask byte out of range: " + w[i]);
          if (type != EV_KEY) continue;
          if (offset * 8 + 7 > KEY_MAX) at.fail("EV_KEY bitmask longer than KEY_MAX");
          for (int bit = 0; bit < 8; ++bit)
            if (byte & (1 << bit)) rec.device.keys.insert(static_cast<std::uint16_t>(offset * 8 + bit));
          declared_keys = true;
        }
        break;
      }
      case 'A': {
        if (w.size() < 5 || w.size() > 6) at.fail("A: needs code min max fuzz flat [resolution]");
        AbsInfo info;
        auto code = parse_int(w[0], 16, at);
        if (code < 0 || code > ABS_MAX) at.fail("ABS code out of range: " + w[0]);
        info.minimum = parse_i32(w[1], at);
        info.maximum = parse_i32(w[2], at);
        info.fuzz = parse_i32(w[3], at);
        info.flat = parse_i32(w[4], at);
        if (w.size() == 6) info.resolution = parse_i32(w[5], at);
        rec.device.abs[static_cast<std::uint16_t>(code)] = info;
        break;
      }
      case 'E': {
        if (w.size() != 4) at.fail("E: needs time type code value");
        EvdevEvent ev;
        ev.time_us = parse_time_us(w[0], at);
        auto type = parse_int(w[1], 16, at), code = parse_int(w[2], 16, at);
        if (type < 0 || type > EV_MAX || code < 0 || code > KEY_MAX)
          at.fail("event type or code out of range");
        ev.type = static_cast<std::uint16_t>(type);
        ev.code = static_cast<std::uint16_t>(code);
        ev.value = parse_i32(w[3], at);
        // Excerpts without B: lines still tell which keys exist through their events.
        if (!declared_keys && ev.type == EV_KEY) rec.device.keys.insert(ev.code);
        rec.events.push_back(ev);
        break;
      }
      default:
        at.fail(std::string("unknown line kind '") + line[0] + ":'");
    }
  }
  if (in.bad()) throw RecordingError(source_name + ": read error");
  return rec;
}

EvdevRecording read_evemu_file(const std::string& path) {
  std::ifstream in = open_recording(path);
  return read_evemu(in, path);
}

}  // namespace hexpen::input
