#pragma once
// Snapping a stroke that was beautified into a straight line on a planar surface (a first part
// of the snapping the pen-UI paper describes): when the line runs within `max_angle_deg` of
// parallel or perpendicular to one of the surface's straight curves, it is turned about its
// midpoint to be exactly so; then it is extended along itself past the volume's bounding box,
// so that a sheet swept from it cuts through the body rather than stopping short.
#include <array>
#include <string>

#include "core/model.hpp"

namespace hexpen::core {

struct LineSnap {
  std::array<double, 3> a{}, b{};  // the line after snapping and extension
  int curve = 0;                   // the curve it was aligned with; 0: none
  std::string alignment;           // "parallel", "perpendicular" or "none"
  double angle_deg = 0;            // how far it was turned
  std::string decision;            // one line for the HUD and the log
};

LineSnap snap_line(const Model& model, int surface_id, int volume_id, const std::array<double, 3>& a,
                   const std::array<double, 3>& b, double max_angle_deg = 5, bool align = true);

}  // namespace hexpen::core
