#pragma once
#include "gestures/stroke2d.hpp"

namespace hexpen::gestures {

// The algebraic (Kasa) circle fit, refined by Gauss-Newton on the geometric distances.
struct CircleFit {
  double cx = 0, cy = 0, radius = 0;
  double rms = 0;  // RMS of |distance to centre - radius|
  bool ok = false;  // false for collinear points (no finite circle)
};
CircleFit fit_circle(const Stroke2D& points);

}  // namespace hexpen::gestures
