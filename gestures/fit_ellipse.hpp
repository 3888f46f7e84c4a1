#pragma once
#include "gestures/stroke2d.hpp"

namespace hexpen::gestures {

// The direct least-squares ellipse (Fitzgibbon, in Halir and Flusser's stable form).
struct EllipseFit {
  double cx = 0, cy = 0, a = 0, b = 0, rotation = 0;  // a >= b, rotation of axis a
  double rms = 0;  // RMS distance to the ellipse (sampled at 720 points)
  bool ok = false;
};
EllipseFit fit_ellipse(const Stroke2D& points);

}  // namespace hexpen::gestures
