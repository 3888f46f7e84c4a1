#pragma once
// The project's own labelled strokes (data/strokes/virtual_pen_primitives.tsv): each of the six
// primitives drawn 30 times by the virtual hand and pen, through a capture and the evdev decoder,
// written in the ../shared/data/README.md TSV format with the primitive as the class. The shared
// sets hold no arcs, ellipses or open splines meant as such; this set does, with what a hand
// adds: lines bowed up to 15 degrees, circles that stop short or overlap by a tenth of a turn,
// a pen-down hook on a third of the strokes, speeds from 80 to 300 mm/s.
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gestures/stroke_dataset.hpp"
#include "tests/gestures/through_a_capture.hpp"
#include "tests/gestures/virtual_hand.hpp"

namespace hexpen::test {

inline constexpr int kPrimitiveDrawings = 30;

// An ideal stroke of `primitive`, about 100 units across.
inline gestures::Stroke2D ideal_primitive(const std::string& primitive, std::mt19937& rng) {
  constexpr double kPi = std::numbers::pi;
  std::uniform_real_distribution<double> unit(0, 1);
  auto between = [&](double a, double b) { return a + (b - a) * unit(rng); };
  gestures::Stroke2D s;
  auto add = [&](double x, double y) { s.push_back({x, y, 0, 1}); };
  if (primitive == "line") {
    // Bowed by up to 15 degrees of arc either way, as a hand bows a line.
    const double bow = between(1, 15) * kPi / 180, side = unit(rng) < 0.5 ? -1 : 1, r = 50 / std::sin(bow / 2);
    for (int i = 0; i <= 40; ++i) {
      const double phi = (i / 40.0 - 0.5) * bow;
      add(50 + r * std::sin(phi), side * r * (std::cos(phi) - std::cos(bow / 2)));
    }
  } else if (primitive == "polyline") {
    const int sides = 2 + int(unit(rng) * 3);
    double x = 0, y = 0, heading = between(0, 2 * kPi);
    add(x, y);
    for (int k = 0; k < sides; ++k) {
      if (k) heading += (unit(rng) < 0.5 ? -1 : 1) * between(60, 140) * kPi / 180;
      const double length = between(40, 100);
      for (int i = 1; i <= 20; ++i) add(x + length * std::cos(heading) * i / 20, y + length * std::sin(heading) * i / 20);
      x += length * std::cos(heading), y += length * std::sin(heading);
    }
  } else if (primitive == "arc" || primitive == "circle" || primitive == "ellipse") {
    const double sweep = primitive == "arc" ? between(70, 270) : between(324, 396);
    const double b = primitive == "ellipse" ? between(0.3, 0.55) : 1;
    const double start = between(0, 2 * kPi);
    for (int i = 0; i <= 80; ++i) {
      const double a = start + sweep * kPi / 180 * i / 80;
      add(50 * std::cos(a), 50 * b * std::sin(a));
    }
  } else {  // spline: an S or a wave, with an inflection or two
    const double waves = between(0.8, 1.4), height = between(15, 30);
    for (int i = 0; i <= 60; ++i) add(100 * i / 60.0, height * std::sin(2 * kPi * waves * i / 60.0));
  }
  // The pen landing: a short hook turning 90-150 degrees before the stroke sets off.
  if (unit(rng) < 1.0 / 3) {
    const double dx = s[1].x - s[0].x, dy = s[1].y - s[0].y, d = std::hypot(dx, dy);
    const double turn = (unit(rng) < 0.5 ? -1 : 1) * between(90, 150) * kPi / 180, length = between(2, 4);
    const double hx = (dx * std::cos(turn) - dy * std::sin(turn)) / d, hy = (dx * std::sin(turn) + dy * std::cos(turn)) / d;
    s.insert(s.begin(), {s[0].x - length * hx, s[0].y - length * hy, 0, 1});
  }
  return s;
}

// Every drawing, in the TSV format: the text of the committed file.
inline std::string primitive_captures_tsv() {
  std::mt19937 rng(97);
  std::ostringstream out;
  out << "# hexpen's own labelled strokes: each primitive drawn " << kPrimitiveDrawings
      << " times by the virtual hand and pen\n# (tests/gestures/primitive_captures.hpp), decoded from "
         "the capture; class = the primitive meant. x, y in tablet mm.\n";
  int index = 0;
  for (const char* primitive : {"line", "polyline", "arc", "circle", "ellipse", "spline"}) {
    for (int k = 0; k < kPrimitiveDrawings; ++k) {
      const auto hand = hand_drawn({ideal_primitive(primitive, rng)}, {180, false}, rng);
      input::VirtualPenOptions pen;
      pen.speed_mm_s = std::uniform_real_distribution<double>(80, 300)(rng);
      const auto strokes = through_a_capture(input::draw_with_virtual_pen(hand, pen), "primitive");
      out << primitive << "\tvirtual-hand\t" << std::lround(pen.speed_mm_s) << "mm/s\t" << index++ << "\t";
      for (std::size_t i = 0; i < strokes.size(); ++i) {
        if (i) out << " | ";
        char text[64];
        for (std::size_t j = 0; j < strokes[i].points.size(); ++j) {
          const auto& p = strokes[i].points[j];
          std::snprintf(text, sizeof text, "%s%.3f,%.3f,%ld", j ? " " : "", p.x, p.y, std::lround(p.t_ms));
          out << text;
        }
      }
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace hexpen::test
