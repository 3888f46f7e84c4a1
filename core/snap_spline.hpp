#pragma once
// Snapping a stroke beautified into a spline onto a curved model curve that is
// no line or circle (a B-spline, an ellipse...): among those near it (SnapIndex), the one with
// the smallest average distance d_avg from the stroke's points, when d_avg is under `overlap`,
// replaces the stroke by its own points between the feet of the stroke's ends (the stroke is
// laid on it, trimmed to where it was drawn); when d_avg is between `overlap` and `offset`, by
// those points moved d_avg sideways towards the stroke (a parallel offset in the surface drawn
// on). Lines and circles snap by snap_line and snap_circle.
#include <array>
#include <string>
#include <vector>

#include "core/snap_index.hpp"
#include "core/snap_line.hpp"

namespace hexpen::core {

struct SplineSnap {
  std::vector<std::array<double, 3>> points;  // after snapping: the curve's, or the stroke's as drawn
  int curve = 0;                              // the curve it was laid on; 0: none (or an extra)
  std::string candidate;                      // what it was laid on: "curve 7", or an extra's name
  std::string alignment = "none";             // "overlap", "offset" or "none"
  double distance = 0;                        // d_avg from that curve
  std::string decision;                       // one line for the HUD and the log
};

// `extra`: candidates besides the model's curves (medial touching sites), by their points.
SplineSnap snap_spline(const SnapIndex& index, const std::vector<std::array<double, 3>>& stroke,
                       const SnapTolerances& tolerances, bool align = true,
                       const std::vector<SnapCandidate>& extra = {});

}  // namespace hexpen::core
