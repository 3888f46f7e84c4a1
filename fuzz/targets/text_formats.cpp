// The journal parser, gesture templates and bindings, and labelled stroke datasets.
#include <sstream>
#include <string>

#include "core/command.hpp"
#include "fuzz/targets.hpp"
#include "gestures/beautify.hpp"
#include "gestures/gesture_bindings.hpp"
#include "gestures/recogniser.hpp"
#include "gestures/expected_primitives.hpp"
#include "gestures/stroke_dataset.hpp"

namespace hexpen::fuzz {

int journal(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line);) {
    if (core::is_blank_or_comment(line)) continue;
    try {
      core::parse_command(line);
    } catch (const core::CommandError&) {
    }
  }
  return 0;
}

int gesture_templates(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  gestures::GestureBindings bindings;
  try {
    std::istringstream in(text);
    bindings = gestures::read_gesture_bindings(in, "fuzz");
  } catch (const gestures::DatasetError&) {
  }
  try {
    std::istringstream in(text);
    const auto templates = gestures::read_stroke_dataset(in, "fuzz");
    const auto recogniser = gestures::make_recogniser(templates, bindings);
    for (const auto& t : templates) recogniser.recognise(t.strokes);
  } catch (const gestures::DatasetError&) {
  }
  return 0;
}

int stroke_dataset(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    for (const auto& sample : gestures::read_stroke_dataset(in, "fuzz"))
      for (const auto& stroke : sample.strokes) gestures::beautify(stroke);
  } catch (const gestures::DatasetError&) {
  }
  return 0;
}

int expected_primitives(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto expected = gestures::ExpectedPrimitives::read(in, "fuzz");
    // Every class name the input might hold, against a few outcomes.
    std::istringstream again(std::string(reinterpret_cast<const char*>(data), size));
    for (std::string row; std::getline(again, row);) {
      const std::string label = row.substr(0, row.find('\t'));
      for (const auto& got : {std::vector<std::string>{}, {"line"}, {"circle", "line"}, {"spline", "spline", "arc"}})
        expected.matches(label, got);
      expected.expected(label);
    }
  } catch (const gestures::DatasetError&) {
  }
  return 0;
}

}  // namespace hexpen::fuzz
