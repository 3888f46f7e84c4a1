#pragma once
// Beautification: the freehand stroke becomes the line, polyline, arc, circle, ellipse or
// spline the user meant (pen-UI paper, section 3). Steps: drop low-pressure hooks at the ends,
// resample to even spacing, Laplacian smoothing, corners from turning angle (confirmed by pen
// slow-down where the stroke has times; a corner within 10 % of an end is a hook, cut off, and
// on a stroke otherwise one piece so is a sharp turn a little farther in; a blunter,
// concentrated turn where a piece strays from its chord is a corner too), then least-squares
// fits decide:
//   closed (end gap under 10 % of the length, or round and going 300 degrees or more round its
//     centre): circle if the circle fit explains it (and at most one corner shows), else
//     an ellipse fit that explains it is a circle when its axes are within a third of each
//     other (a hand's circle comes out squashed) and an ellipse when flatter, else a closed
//     polyline if it has corners, else a spline; an oval may show its two narrow ends as
//     corners, and one going 300 degrees round the ellipse's centre is closed though its gap is wide;
//   open without corners: line (also when bowed, turning under 45 degrees round its circle),
//     else arc (a circle fit that explains it), else spline;
//   open with corners (or without, when a blunt turn shows, as a quick pen rounds its
//     corners): polyline if every piece is straight (RMS under 5 % of the piece's
//     length, leaving out the rounded point beside each corner; with one corner, under 8 % for
//     arms that bow one way), else spline.
// The seed's rule (end gap over length above 0.99: line, below 0.06: circle, else spline) is
// kept as seed_rule_classify() for comparison.
#include "gestures/primitive2d.hpp"

namespace hexpen::gestures {

struct BeautifyOptions {
  int resample_points = 64;
  double line_tolerance = 0.01;     // RMS over length under which a stroke is a line
  double piece_tolerance = 0.05;    // RMS over a piece's length under which it is a polyline's segment
  double circle_tolerance = 0.02;   // RMS over length under which a circle or arc explains it
  double ellipse_tolerance = 0.02;
  double circle_min_aspect = 0.65;  // a closed oval with minor over major axis above this is a circle
  double corner_angle_deg = 55;     // turning angle over the window that makes a corner
  double blunt_corner_angle_deg = 30;  // a lesser turn makes one where a piece strays from its chord
  double closed_gap = 0.10;         // end gap over length under which the stroke is closed
  double closed_sweep_deg = 300;    // or: a round stroke going this far round its centre
  double arc_min_sweep_deg = 45;    // an open stroke turning less round its circle is a line...
  double bowed_line_tolerance = 0.035; // ...if its RMS over length from the line is under this
  double hook_fraction = 0.1;       // a corner nearer an end than this share of the length is a hook
  // On a stroke that is otherwise one piece, a corner turning more than doubling_back_deg within
  // doubling_back_hook_fraction of an end is a hook too; or more than sharp_hook_deg within
  // sharp_hook_fraction (the short arm of a check is longer).
  double doubling_back_deg = 120;
  double doubling_back_hook_fraction = 0.22;
  double sharp_hook_deg = 90;
  double sharp_hook_fraction = 0.15;
  // A stroke with one corner (a v, a check) whose two arms each bow one way, turning under
  // bowed_arm_turn_deg, is a polyline up to this RMS over an arm's length: a quick hand bows
  // its arms. An arm that bends both ways (an S, further from its chord than s_curve_fraction
  // on both sides) is a curve, as a curly brace's arms are.
  double bowed_arm_tolerance = 0.08;
  double bowed_arm_turn_deg = 120;
  double s_curve_fraction = 0.02;
};

Primitive2D beautify(const Stroke2D& stroke, const BeautifyOptions& options = {});

PrimitiveKind seed_rule_classify(const Stroke2D& stroke);

}  // namespace hexpen::gestures
