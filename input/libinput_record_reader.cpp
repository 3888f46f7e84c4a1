#include "input/libinput_record_reader.hpp"
#include "input/recording_file.hpp"
#include "input/timestamp.hpp"

#include <linux/input-event-codes.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace hexpen::input {
namespace {

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw RecordingError(source + ":" + std::to_string(line) + ": " + what);
}

std::vector<long long> int_list(const std::string& text, const std::string& source, int line) {
  std::vector<long long> out;
  auto open = text.find('['), close = text.find(']');
  if (open == std::string::npos || close == std::string::npos || close < open)
    fail(source, line, "expected a [list]");
  std::string body = text.substr(open + 1, close - open - 1);
  std::size_t pos = 0;
  while (pos < body.size()) {
    auto comma = body.find(',', pos);
    std::string item = body.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) {
      errno = 0;
      char* end = nullptr;
      long long v = std::strtoll(item.c_str(), &end, 0);
      if (errno || *end) fail(source, line, "not a number: '" + item + "'");
      out.push_back(v);
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

std::size_t indent(const std::string& line) { return line.find_first_not_of(' '); }

// The code of an indented "N: [...]" line (under codes: or absinfo:) as its digits, or "".
// (Hand-written: std::regex's matcher recursed once per character of the line and overflowed
// the stack on a 40 kB one, found by fuzz_libinput_record.)
std::string code_of(const std::string& line) {
  std::size_t i = 0;
  while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
  if (i == 0) return {};
  const std::size_t first = i;
  while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
  if (i == first || line.compare(i, 3, ": [") != 0) return {};
  return line.substr(first, i - first);
}

}  // namespace

std::vector<EvdevRecording> read_libinput_record(std::istream& in, const std::string& source) {
  std::vector<EvdevRecording> out;
  enum class Section { None, Codes, Absinfo, Events } section = Section::None;
  std::size_t section_indent = 0;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t ind = indent(line);
    if (ind == std::string::npos) continue;
    std::string body = line.substr(ind);
    if (body[0] == '#') continue;
    if (section != Section::None && section != Section::Events && ind <= section_indent)
      section = Section::None;

    if (body.rfind("- node:", 0) == 0) {  // a new device
      out.emplace_back();
      section = Section::None;
      continue;
    }
    if (out.empty()) continue;  // the header before the first device
    EvdevRecording& rec = out.back();
    if (body.rfind("name:", 0) == 0 && section == Section::None) {
      auto q1 = body.find('"'), q2 = body.rfind('"');
      rec.device.name = q1 != std::string::npos && q2 > q1 ? body.substr(q1 + 1, q2 - q1 - 1) : body.substr(5);
    } else if (body.rfind("id:", 0) == 0 && section == Section::None) {
      auto id = int_list(body, source, line_no);
      if (id.size() != 4) fail(source, line_no, "id: needs [bus, vendor, product, version]");
      rec.device.bustype = static_cast<std::uint16_t>(id[0]);
      rec.device.vendor = static_cast<std::uint16_t>(id[1]);
      rec.device.product = static_cast<std::uint16_t>(id[2]);
      rec.device.version = static_cast<std::uint16_t>(id[3]);
    } else if (body == "codes:") {
      section = Section::Codes, section_indent = ind;
    } else if (body == "absinfo:") {
      section = Section::Absinfo, section_indent = ind;
    } else if (body == "events:") {
      section = Section::Events, section_indent = ind;
    } else if (const std::string digits = section == Section::Codes ? code_of(line) : ""; !digits.empty()) {
      if (digits.size() <= 4 && std::stoi(digits) == EV_KEY)
        for (long long key : int_list(body, source, line_no))
          if (key >= 0 && key <= KEY_MAX) rec.device.keys.insert(static_cast<std::uint16_t>(key));
    } else if (const std::string digits = section == Section::Absinfo ? code_of(line) : ""; !digits.empty()) {
      const int code = digits.size() <= 4 ? std::stoi(digits) : ABS_MAX + 1;
      auto v = int_list(body, source, line_no);
      if (code > ABS_MAX || v.size() < 5) fail(source, line_no, "absinfo needs code: [min, max, fuzz, flat, res]");
      rec.device.abs[static_cast<std::uint16_t>(code)] = {int(v[0]), int(v[1]), int(v[2]), int(v[3]), int(v[4])};
    } else if (section == Section::Events && body.rfind("- [", 0) == 0) {
      auto v = int_list(body, source, line_no);
      if (v.size() != 5) fail(source, line_no, "an evdev event needs [sec, usec, type, code, value]");
      const auto t = timestamp_us(v[0], v[1]);
      if (!t || v[2] < 0 || v[2] > EV_MAX || v[3] < 0 || v[3] > KEY_MAX || v[4] < INT32_MIN || v[4] > INT32_MAX)
        fail(source, line_no, "event out of range");
      rec.events.push_back({*t, static_cast<std::uint16_t>(v[2]),
                            static_cast<std::uint16_t>(v[3]), static_cast<std::int32_t>(v[4])});
    }
  }
  if (in.bad()) throw RecordingError(source + ": read error");
  if (out.empty()) throw RecordingError(source + ": no devices in this libinput recording");
  return out;
}

std::vector<EvdevRecording> read_libinput_record_file(const std::string& path) {
  std::ifstream in = open_recording(path);
  return read_libinput_record(in, path);
}

}  // namespace hexpen::input
