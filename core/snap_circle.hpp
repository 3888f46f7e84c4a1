#pragma once
// Snapping a stroke beautified into a circle or an arc, drawn on a planar surface (pen-UI paper,
// section 3: concentric snapping). Among the model's circular curves near it (SnapIndex) whose
// axis is within `max_angle_deg` of the drawn circle's, the one whose centre lies nearest the
// drawn centre in the drawn circle's plane, within `offset`, lends its centre and axis
// (concentric); when the radii also differ by under `overlap`, its radius too (overlap: the
// stroke is laid on that curve). An arc is taken whole: the cut it is drawn for is the ring
// round the feature, swept through the volume.
#include <array>
#include <string>

#include "core/model.hpp"
#include "core/snap_index.hpp"
#include "core/snap_line.hpp"

namespace hexpen::core {

struct Circle3 {
  std::array<double, 3> centre{}, axis{};  // axis: unit normal of the circle's plane
  double radius = 0;
};

struct CircleSnap {
  Circle3 circle;                   // after snapping
  int curve = 0;                    // the circular curve it was aligned with; 0: none
  std::string alignment = "none";   // "overlap", "concentric" or "none"
  double centre_distance = 0;       // from the drawn centre to that curve's axis, in the plane
  double radius_difference = 0;     // |drawn radius - curve's radius|
  std::string decision;             // one line for the HUD and the log
};

CircleSnap snap_circle(const SnapIndex& index, const Circle3& drawn, const SnapTolerances& tolerances,
                       bool align = true);

}  // namespace hexpen::core
