#pragma once
// Reads `libinput record` YAML (format version 1), the subset that carries the events: per
// device its evdev name, id, codes and absinfo, and its events' "evdev:" lists of
// [sec, usec, type, code, value]. The file is read line by line, as libinput writes it (one
// event per line), without a general YAML parser.
#include <istream>
#include <string>
#include <vector>

#include "input/evdev_recording.hpp"

namespace hexpen::input {

// One recording per device of the file.
std::vector<EvdevRecording> read_libinput_record(std::istream& in, const std::string& source_name);
std::vector<EvdevRecording> read_libinput_record_file(const std::string& path);

}  // namespace hexpen::input
