#pragma once
#include "gestures/stroke2d.hpp"

namespace hexpen::gestures {

// Laplacian smoothing: each inner point moves `lambda` of the way to its neighbours' midpoint,
// `iterations` times; the ends stay (they carry the user's intent).
Stroke2D laplacian_smooth(const Stroke2D& stroke, int iterations = 3, double lambda = 0.5);

}  // namespace hexpen::gestures
