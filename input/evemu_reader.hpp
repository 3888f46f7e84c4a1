#pragma once
// Reads `evemu-record` text: the device header (N:, I:, B:, A: lines, or the commented
// "# Input device ..." header of older evemu versions) and the E: event lines.
#include <istream>
#include <string>

#include "input/evdev_recording.hpp"

namespace hexpen::input {

// `source_name` appears in error messages ("FILE:LINE: ...").
EvdevRecording read_evemu(std::istream& in, const std::string& source_name);
EvdevRecording read_evemu_file(const std::string& path);

}  // namespace hexpen::input
