#pragma once
// The project's gesture-session capture (tests/gestures/fixtures/gesture_session.evemu): every
// bound gesture drawn once by the virtual hand, with the barrel button where its binding needs
// it and without where it does not, then a freehand line without the button (geometry).
#include <algorithm>
#include <random>

#include "gestures/gesture_bindings.hpp"
#include "gestures/stroke_dataset.hpp"
#include "input/virtual_pen.hpp"
#include "tests/gestures/virtual_hand.hpp"

namespace hexpen::test {

inline input::EvdevRecording gesture_session(const std::vector<gestures::LabelledSample>& templates,
                                             const gestures::GestureBindings& bindings) {
  std::mt19937 rng(14);
  std::vector<input::VirtualPenStroke> strokes;
  for (const auto& b : bindings.list) {
    const auto t = std::find_if(templates.begin(), templates.end(), [&](auto& s) { return s.label == b.gesture; });
    if (t == templates.end()) continue;
    const auto drawn = hand_drawn(t->strokes, {std::min(10.0, b.rotation_deg), !b.without_button}, rng);
    strokes.insert(strokes.end(), drawn.begin(), drawn.end());
  }
  gestures::MultiStroke wavy{{}};
  for (int i = 0; i <= 40; ++i) wavy[0].push_back({i * 2.5, 4 * std::sin(i * 0.2), 0});
  const auto line = hand_drawn(wavy, {5, false}, rng);
  strokes.insert(strokes.end(), line.begin(), line.end());
  input::VirtualPenOptions options;
  options.pause_s = 0.7;  // longer than the multistroke gap: each gesture stands alone
  options.speed_mm_s = 250;
  return input::draw_with_virtual_pen(strokes, options);
}

}  // namespace hexpen::test
