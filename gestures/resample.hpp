#pragma once
#include "gestures/stroke2d.hpp"

namespace hexpen::gestures {

// n points equally spaced along the stroke's path, first and last kept; time and pressure are
// interpolated along with position. A stroke of zero length yields n copies of its first point;
// an empty stroke yields an empty one. n >= 2.
Stroke2D resample(const Stroke2D& stroke, int n);

}  // namespace hexpen::gestures
