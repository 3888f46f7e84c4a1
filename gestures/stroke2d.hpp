#pragma once
// A 2D pen stroke in any unit (tablet mm, screen pixels, dataset units) with optional times.
#include <vector>

namespace hexpen::gestures {

struct Point2 {
  double x = 0, y = 0;
  double t_ms = 0;       // time since some origin; 0 when unknown
  double pressure = 1;   // 0..1; 1 when the source has none (mouse, datasets)
};

using Stroke2D = std::vector<Point2>;

// A gesture may take several strokes (an "x" drawn as two lines).
using MultiStroke = std::vector<Stroke2D>;

}  // namespace hexpen::gestures
