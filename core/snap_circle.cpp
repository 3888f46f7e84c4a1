#include "core/snap_circle.hpp"

#include <cmath>
#include <cstdio>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hexpen::core {
namespace {

Eigen::Vector3d vec(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }
std::array<double, 3> arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

CircleSnap snap_circle(const SnapIndex& index, const Circle3& drawn, const SnapTolerances& tol, bool align) {
  CircleSnap snap;
  snap.circle = drawn;
  const Eigen::Vector3d centre = vec(drawn.centre);
  Eigen::Vector3d axis = vec(drawn.axis);
  if (!(drawn.radius > 0) || axis.norm() < 1e-12 || !centre.allFinite()) {
    snap.decision = "no snap: the circle is degenerate";
    return snap;
  }
  axis.normalize();
  snap.circle.axis = arr(axis);
  if (align && tol.offset > 0) {
    const double max_sin = std::sin(tol.max_angle_deg * M_PI / 180);
    // Candidates within the drawn circle's box grown by the offset tolerance.
    std::vector<std::array<double, 3>> box;
    for (int k = 0; k < 3; ++k)
      for (double s : {-1.0, 1.0}) {
        Eigen::Vector3d p = centre;
        p[k] += s * drawn.radius;
        box.push_back(arr(p));
      }
    const SnapCurve* best = nullptr;
    double best_distance = tol.offset;
    for (const SnapCurve* c : index.near(box, tol.offset)) {
      if (c->kind != SnapCurve::Kind::Circle) continue;
      const Eigen::Vector3d c_axis = vec(c->axis);
      if (c_axis.cross(axis).norm() > max_sin) continue;  // not parallel
      const Eigen::Vector3d off = vec(c->centre) - centre;
      const double in_plane = (off - off.dot(axis) * axis).norm();
      if (in_plane < best_distance) best = c, best_distance = in_plane;
    }
    if (best) {
      Eigen::Vector3d c_axis = vec(best->axis);
      if (c_axis.dot(axis) < 0) c_axis = -c_axis;
      // The curve's axis, through the drawn circle's plane.
      const Eigen::Vector3d off = vec(best->centre) - centre;
      const Eigen::Vector3d foot = vec(best->centre) - (off.dot(c_axis)) * c_axis;
      snap.circle.centre = arr(foot), snap.circle.axis = arr(c_axis);
      snap.curve = best->id, snap.centre_distance = best_distance;
      snap.radius_difference = std::abs(drawn.radius - best->radius);
      snap.alignment = "concentric";
      if (snap.radius_difference < tol.overlap) snap.circle.radius = best->radius, snap.alignment = "overlap";
    }
  }
  char text[200];
  if (snap.alignment == "overlap")
    std::snprintf(text, sizeof text, "circle laid on curve %d (centre %.3g, radius %.3g off)", snap.curve,
                  snap.centre_distance, snap.radius_difference);
  else if (snap.alignment == "concentric")
    std::snprintf(text, sizeof text, "circle made concentric with curve %d (centre %.3g off), radius %.4g", snap.curve,
                  snap.centre_distance, snap.circle.radius);
  else
    std::snprintf(text, sizeof text, "circle kept as drawn, radius %.4g", snap.circle.radius);
  snap.decision = text;
  return snap;
}

}  // namespace hexpen::core
