#include "core/snap_spline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hexpen::core {
namespace {

Eigen::Vector3d vec(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

// The nearest point of a polyline to p: its distance and where it lies, as a fractional index
// along the polyline (2.5: halfway between points 2 and 3).
struct Foot {
  double distance = 1e300, at = 0;
};
Foot foot_on(const std::vector<std::array<double, 3>>& line, const Eigen::Vector3d& p) {
  Foot best;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector3d a = vec(line[i]), d = vec(line[i + 1]) - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0;
    if (const double dist = (a + t * d - p).norm(); dist < best.distance) best = {dist, double(i) + t};
  }
  return best;
}

std::array<double, 3> point_at(const std::vector<std::array<double, 3>>& line, double at) {
  const std::size_t i = std::min(std::size_t(at), line.size() - 2);
  const double t = at - double(i);
  const Eigen::Vector3d p = (1 - t) * vec(line[i]) + t * vec(line[i + 1]);
  return {p.x(), p.y(), p.z()};
}

// Moves a curve's points by `distance` sideways towards the stroke, in the plane the two span
// (the surface drawn on): the parallel offset of the curve. False when no such plane shows (the
// stroke runs along the curve's own line).
bool offset_towards(std::vector<std::array<double, 3>>& curve, const std::vector<std::array<double, 3>>& stroke,
                    double distance) {
  if (curve.size() < 2) return false;
  std::vector<Eigen::Vector3d> tangent(curve.size()), to_stroke(curve.size());
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < curve.size(); ++i) {
    tangent[i] = (vec(curve[std::min(i + 1, curve.size() - 1)]) - vec(curve[i > 0 ? i - 1 : 0])).normalized();
    const Foot f = foot_on(stroke, vec(curve[i]));
    to_stroke[i] = vec(point_at(stroke, f.at)) - vec(curve[i]);
    normal += tangent[i].cross(to_stroke[i]);
  }
  if (normal.norm() < 1e-12 || !normal.allFinite()) return false;
  normal.normalize();
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const Eigen::Vector3d side = normal.cross(tangent[i]).normalized();  // towards the stroke
    if (!side.allFinite()) return false;
    const Eigen::Vector3d p = vec(curve[i]) + distance * side;
    curve[i] = {p.x(), p.y(), p.z()};
  }
  return true;
}

}  // namespace

SplineSnap snap_spline(const SnapIndex& index, const std::vector<std::array<double, 3>>& stroke,
                       const SnapTolerances& tol, bool align, const std::vector<SnapCandidate>& extra) {
  SplineSnap snap;
  snap.points = stroke;
  if (stroke.size() < 2) {
    snap.decision = "no snap: the stroke has fewer than two points";
    return snap;
  }
  for (const auto& p : stroke)
    if (!vec(p).allFinite()) {
      snap.decision = "no snap: the stroke has a point that is not a number";
      return snap;
    }
  // The candidates as polylines: the model's curved curves near the stroke, and the extras.
  struct Candidate {
    std::string name;
    int curve = 0;
    const std::vector<std::array<double, 3>>* points = nullptr;
  };
  std::vector<Candidate> candidates;
  const double reach = std::max(tol.overlap, tol.offset);
  if (align && reach > 0) {
    for (const SnapCurve* c : index.near(stroke, reach))
      if (c->kind == SnapCurve::Kind::Other && c->samples.size() >= 2)
        candidates.push_back({"curve " + std::to_string(c->id), c->id, &c->samples});
    for (const auto& e : extra)
      if (e.points.size() >= 2) candidates.push_back({e.name, 0, &e.points});
  }
  const Candidate* best = nullptr;
  for (const auto& c : candidates) {
    double sum = 0;
    for (const auto& p : stroke) sum += foot_on(*c.points, vec(p)).distance;
    const double d_avg = sum / double(stroke.size());
    if (d_avg < reach && (!best || d_avg < snap.distance)) best = &c, snap.distance = d_avg;
  }
  if (!best) {
    snap.decision = "spline kept as drawn";
    return snap;
  }
  // The candidate's points between the feet of the stroke's ends, in the order it was drawn.
  const auto& line = *best->points;
  const double from = foot_on(line, vec(stroke.front())).at, to = foot_on(line, vec(stroke.back())).at;
  snap.points = {point_at(line, from)};
  const double step = from < to ? 1 : -1;
  for (double k = from < to ? std::floor(from) + 1 : std::ceil(from) - 1; (to - k) * step > 1e-9; k += step)
    snap.points.push_back(line[std::size_t(k)]);
  snap.points.push_back(point_at(line, to));
  snap.curve = best->curve, snap.candidate = best->name, snap.alignment = "overlap";
  char text[200];
  if (snap.distance >= tol.overlap && offset_towards(snap.points, stroke, snap.distance)) {
    snap.alignment = "offset";
    std::snprintf(text, sizeof text, "spline made parallel to %s, %.3g from it", best->name.c_str(), snap.distance);
    snap.decision = text;
    return snap;
  }
  if (snap.distance >= tol.overlap) {
    snap.points = stroke, snap.curve = 0, snap.candidate.clear(), snap.alignment = "none";
    snap.decision = "spline kept as drawn (no side to offset " + best->name + " to)";
    return snap;
  }
  std::snprintf(text, sizeof text, "spline laid on %s (%.3g from it)", best->name.c_str(), snap.distance);
  snap.decision = text;
  return snap;
}

}  // namespace hexpen::core
