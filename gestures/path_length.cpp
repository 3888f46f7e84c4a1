#include "gestures/path_length.hpp"

#include <cmath>

namespace hexpen::gestures {

double path_length(const Stroke2D& stroke) {
  double length = 0;
  for (std::size_t i = 1; i < stroke.size(); ++i)
    length += std::hypot(stroke[i].x - stroke[i - 1].x, stroke[i].y - stroke[i - 1].y);
  return length;
}

}  // namespace hexpen::gestures
