#include "core/snap_spline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Core>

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

}  // namespace

SplineSnap snap_spline(const SnapIndex& index, const std::vector<std::array<double, 3>>& stroke,
                       const SnapTolerances& tol, bool align) {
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
  const SnapCurve* best = nullptr;
  if (align && tol.overlap > 0)
    for (const SnapCurve* c : index.near(stroke, tol.overlap)) {
      if (c->kind != SnapCurve::Kind::Other || c->samples.size() < 2) continue;
      double sum = 0;
      for (const auto& p : stroke) sum += foot_on(c->samples, vec(p)).distance;
      const double d_avg = sum / double(stroke.size());
      if (d_avg < tol.overlap && (!best || d_avg < snap.distance)) best = c, snap.distance = d_avg;
    }
  char text[160];
  if (!best) {
    std::snprintf(text, sizeof text, "spline kept as drawn");
    snap.decision = text;
    return snap;
  }
  // The curve's points between the feet of the stroke's ends, in the order the stroke was drawn.
  const auto& line = best->samples;
  const double from = foot_on(line, vec(stroke.front())).at, to = foot_on(line, vec(stroke.back())).at;
  snap.points = {point_at(line, from)};
  const double step = from < to ? 1 : -1;
  for (double k = from < to ? std::floor(from) + 1 : std::ceil(from) - 1; (to - k) * step > 1e-9; k += step)
    snap.points.push_back(line[std::size_t(k)]);
  snap.points.push_back(point_at(line, to));
  snap.curve = best->id, snap.alignment = "overlap";
  std::snprintf(text, sizeof text, "spline laid on curve %d (%.3g from it)", best->id, snap.distance);
  snap.decision = text;
  return snap;
}

}  // namespace hexpen::core
