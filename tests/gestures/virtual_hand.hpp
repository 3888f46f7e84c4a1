#pragma once
// The virtual hand of the project's captures: takes a gesture's ideal strokes (a built-in
// template) and draws them as a person would, at a random place, size, slant and proportion,
// with a slow wobble and either drawing direction, as virtual-pen strokes in tablet mm.
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "gestures/stroke2d.hpp"
#include "input/virtual_pen.hpp"

namespace hexpen::test {

struct HandVariation {
  double max_rotation_deg = 12;
  bool barrel = false;
};

inline std::vector<input::VirtualPenStroke> hand_drawn(const gestures::MultiStroke& ideal, const HandVariation& v,
                                                       std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  auto between = [&](double a, double b) { return a + (b - a) * unit(rng); };
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : ideal)
    for (const auto& p : s) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const double size = std::max(x1 - x0, y1 - y0), cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  const double mm = between(25, 60) / size, aspect = between(0.88, 1.12);
  const double angle = between(-v.max_rotation_deg, v.max_rotation_deg) * std::numbers::pi / 180;
  const double wobble = 0.012 * size, phase = between(0, 6.3), freq = between(1.5, 3);
  const double at_x = between(60, 160), at_y = between(40, 100);
  const bool reverse = unit(rng) < 0.5 && ideal.size() == 1;
  std::vector<input::VirtualPenStroke> out;
  for (const auto& s : ideal) {
    input::VirtualPenStroke stroke;
    stroke.barrel = v.barrel;
    stroke.pressure = between(0.35, 0.8);
    if (!out.empty()) stroke.pause_before_s = between(0.15, 0.35);  // the next stroke of the same gesture
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double u = double(i) / std::max<std::size_t>(1, s.size() - 1);
      const double x = (s[i].x - cx) * aspect + wobble * std::sin(freq * 6.283 * u + phase);
      const double y = (s[i].y - cy) / aspect + wobble * std::cos(freq * 5.1 * u + phase);
      stroke.path.push_back({at_x + mm * (x * std::cos(angle) - y * std::sin(angle)),
                             at_y + mm * (x * std::sin(angle) + y * std::cos(angle))});
    }
    if (reverse) std::reverse(stroke.path.begin(), stroke.path.end());
    out.push_back(std::move(stroke));
  }
  return out;
}

}  // namespace hexpen::test
