#pragma once
// Reads `evtest` text logs: the header ("Input device ID: ...", "Input device name: ...", the
// "Event code N (NAME)" tree with Value/Min/Max/Fuzz/Flat/Resolution lines) and the
// "Event: time S.US, type T (..), code C (..), value V" and "-------------- SYN_REPORT" lines
// (older evtest writes "Report Sync"). Lines of other kinds ("...", comments) are skipped.
#include <istream>
#include <string>

#include "input/evdev_recording.hpp"

namespace hexpen::input {

EvdevRecording read_evtest(std::istream& in, const std::string& source_name);
EvdevRecording read_evtest_file(const std::string& path);

}  // namespace hexpen::input
