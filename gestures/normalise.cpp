#include "gestures/normalise.hpp"

#include <algorithm>
#include <limits>

namespace hexpen::gestures {

Stroke2D normalise(const Stroke2D& stroke) {
  if (stroke.empty()) return {};
  double cx = 0, cy = 0;
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
  double min_y = min_x, max_y = -min_x;
  for (const auto& p : stroke) {
    cx += p.x, cy += p.y;
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  cx /= stroke.size(), cy /= stroke.size();
  double extent = std::max(max_x - min_x, max_y - min_y);
  double scale = extent > 0 ? 1.0 / extent : 1.0;
  Stroke2D out = stroke;
  for (auto& p : out) p.x = (p.x - cx) * scale, p.y = (p.y - cy) * scale;
  return out;
}

}  // namespace hexpen::gestures
