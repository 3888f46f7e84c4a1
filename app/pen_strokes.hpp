#pragma once
// The one place where the input layer's strokes become the gestures layer's: tablet mm and
// microseconds to points with times in ms and pressure; the lower barrel button to `barrel`.
#include "gestures/stroke_role.hpp"
#include "input/stroke.hpp"

namespace hexpen::app {

inline gestures::DrawnStroke drawn_stroke(const input::Stroke& s) {
  gestures::DrawnStroke d;
  d.barrel = (s.buttons_held & input::kBarrel1) != 0;
  d.points.reserve(s.samples.size());
  for (const auto& p : s.samples) d.points.push_back({p.x_mm, p.y_mm, p.time_us / 1000.0, p.pressure});
  return d;
}

}  // namespace hexpen::app
