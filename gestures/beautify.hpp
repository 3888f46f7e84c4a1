#pragma once
// Beautification: the freehand stroke becomes the line, polyline, arc, circle, ellipse or
// spline the user meant (pen-UI paper, section 3). Steps: drop low-pressure hooks at the ends,
// resample to even spacing, Laplacian smoothing, corners from turning angle (confirmed by pen
// slow-down where the stroke has times), then least-squares fits decide:
//   closed (end gap under 10 % of the length): circle if the circle fit explains it, else
//     ellipse, else a closed polyline if it has corners, else a spline;
//   open without corners: line, else arc (a circle fit that explains it), else spline;
//   open with corners: polyline if every piece is straight, else spline.
// The seed's rule (end gap over length above 0.99: line, below 0.06: circle, else spline) is
// kept as seed_rule_classify() for comparison.
#include "gestures/primitive2d.hpp"

namespace hexpen::gestures {

struct BeautifyOptions {
  int resample_points = 64;
  double line_tolerance = 0.01;     // RMS over length under which a piece is straight
  double circle_tolerance = 0.02;   // RMS over length under which a circle or arc explains it
  double ellipse_tolerance = 0.02;
  double corner_angle_deg = 55;     // turning angle over the window that makes a corner
  double closed_gap = 0.10;         // end gap over length under which the stroke is closed
};

Primitive2D beautify(const Stroke2D& stroke, const BeautifyOptions& options = {});

PrimitiveKind seed_rule_classify(const Stroke2D& stroke);

}  // namespace hexpen::gestures
