#include "input/recording_file.hpp"

#include <cerrno>
#include <cstring>

#include "input/evdev_recording.hpp"

namespace hexpen::input {

std::ifstream open_recording(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RecordingError(path + ": cannot open: " + std::strerror(errno));
  return in;
}

}  // namespace hexpen::input
