#pragma once
// Snapping a stroke that was beautified into a straight line on a planar surface, as the pen-UI
// paper (seed 002, section 3) and seed 000 describe, for lines:
//  - when the line runs within `max_angle_deg` of parallel to a straight candidate (the
//    surface's straight curves, and any extra ones such as medial touching curves), it is made
//    exactly parallel; by its average distance d_avg from the nearest such candidate it is then
//    laid on it (d_avg under `overlap`), kept at d_avg from it (an offset, under `offset`), or
//    only turned about its midpoint; else, within the angle of perpendicular, made perpendicular;
//  - an end within `vertex` of one of the surface's vertices moves the line through it (unless
//    it was laid on a curve);
//  - with a SnapIndex, the candidates are the model's curves near the stroke that lie in the
//    surface's plane (so also those of coplanar neighbours); without, the surface's own curves;
//  - it is extended along itself past the volume's bounding box, so that a sheet swept from it
//    cuts through the body rather than stopping short.
// Distances are in model units; the pen session gives them as pixels at the stroke, so that
// snapping feels the same at any zoom.
#include <array>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/snap_index.hpp"

namespace hexpen::core {

struct LineSnap {
  std::array<double, 3> a{}, b{};  // the line after snapping and extension
  int curve = 0;                   // the curve it was aligned with; 0: none (or an extra candidate)
  std::string candidate;           // what it was aligned with: "curve 4", or an extra's name
  std::string alignment;           // "overlap", "offset", "parallel", "perpendicular" or "none"
  double angle_deg = 0;            // how far it was turned
  double distance = 0;             // d_avg from the candidate (overlap, offset, parallel)
  int vertex = 0;                  // the vertex it was moved through; 0: none
  std::string decision;            // one line for the HUD and the log
};

struct SnapTolerances {
  double max_angle_deg = 5;
  double overlap = 0, offset = 0, vertex = 0;  // model units; 0: that snap is off
};

// A snap candidate that is not one of the model's curves (a medial touching site): lines snap
// to its chord a-b, splines (snap_spline) to `points` when it has them.
struct SnapCandidate {
  std::string name;  // "touching site of surface 3"
  std::array<double, 3> a{}, b{};
  std::vector<std::array<double, 3>> points;  // along it, from a to b; empty: the segment a-b
};

LineSnap snap_line(const Model& model, int surface_id, int volume_id, const std::array<double, 3>& a,
                   const std::array<double, 3>& b, const SnapTolerances& tolerances = {}, bool align = true,
                   const std::vector<SnapCandidate>& extra = {}, const SnapIndex* index = nullptr);

}  // namespace hexpen::core
