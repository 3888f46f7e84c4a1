#pragma once
#include <fstream>
#include <string>

namespace hexpen::input {

// Opens a recording for reading; throws RecordingError naming the path when it cannot.
std::ifstream open_recording(const std::string& path);

}  // namespace hexpen::input
