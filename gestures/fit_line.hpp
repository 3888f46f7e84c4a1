#pragma once
#include "gestures/stroke2d.hpp"

namespace hexpen::gestures {

// Total least squares: the line minimising the orthogonal distances (the principal axis).
struct LineFit {
  double px = 0, py = 0;  // a point on the line (the centroid)
  double dx = 1, dy = 0;  // unit direction
  double rms = 0;         // RMS orthogonal distance
};
LineFit fit_line(const Stroke2D& points);

}  // namespace hexpen::gestures
