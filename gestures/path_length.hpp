#pragma once
#include "gestures/stroke2d.hpp"

namespace hexpen::gestures {

// Sum of the segment lengths of the polyline through the stroke's points.
double path_length(const Stroke2D& stroke);

}  // namespace hexpen::gestures
