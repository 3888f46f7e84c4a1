#pragma once
#include "gestures/stroke2d.hpp"

namespace hexpen::gestures {

// Translates the stroke's centroid to the origin and scales it uniformly so that the longer side
// of its bounding box is 1: position and size no longer matter, the aspect ratio is kept (a line
// stays a line). A stroke with no extent is only translated.
Stroke2D normalise(const Stroke2D& stroke);

}  // namespace hexpen::gestures
