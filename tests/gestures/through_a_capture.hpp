#pragma once
// Writes a virtual-pen recording as an evemu capture and reads it back the way `hexpen` does:
// the strokes a real session with that drawing would get.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/pen_strokes.hpp"
#include "input/evemu_writer.hpp"
#include "input/replay_summary.hpp"

namespace hexpen::test {

inline std::vector<gestures::DrawnStroke> through_a_capture(const input::EvdevRecording& rec, const std::string& name) {
  const auto path = (std::filesystem::temp_directory_path() / ("hexpen_" + name + "_" + std::to_string(::getpid()) + ".evemu")).string();
  {
    input::EvemuWriter writer(path, rec.device);
    for (const auto& e : rec.events) writer.write(e);
  }
  const auto replay = input::replay_recording(path, input::RecordingFormat::Auto, true);
  std::filesystem::remove(path);
  std::vector<gestures::DrawnStroke> strokes;
  for (const auto& s : replay.devices.at(0).stroke_list) strokes.push_back(app::drawn_stroke(s));
  return strokes;
}

}  // namespace hexpen::test
