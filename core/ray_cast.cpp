#include "core/ray_cast.hpp"

#include <cmath>

#include "core/model.hpp"

namespace hexpen::core {
namespace {

using V = std::array<double, 3>;
V sub(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V to_v(const std::array<float, 3>& p) { return {p[0], p[1], p[2]}; }

}  // namespace

std::optional<RayHit> ray_cast(const TriangleMesh& mesh, const Point3& o, const Point3& d) {
  std::optional<RayHit> best;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const V a = to_v(mesh.positions[mesh.triangles[t][0]]);
    const V b = to_v(mesh.positions[mesh.triangles[t][1]]);
    const V c = to_v(mesh.positions[mesh.triangles[t][2]]);
    const V e1 = sub(b, a), e2 = sub(c, a);
    const V p = cross(d, e2);
    const double det = dot(e1, p);
    if (std::abs(det) < 1e-12) continue;  // parallel to the triangle
    const double inv = 1 / det;
    const V s = sub(o, a);
    const double u = dot(s, p) * inv;
    if (u < 0 || u > 1) continue;
    const V q = cross(s, e1);
    const double v = dot(d, q) * inv;
    if (v < 0 || u + v > 1) continue;
    const double dist = dot(e2, q) * inv;
    if (dist <= 0 || (best && dist >= best->distance)) continue;
    best = RayHit{{o[0] + dist * d[0], o[1] + dist * d[1], o[2] + dist * d[2]}, mesh.triangle_surface[t], dist};
  }
  return best;
}

ProjectedStroke project_stroke(const TriangleMesh& mesh, const std::vector<std::pair<Point3, Point3>>& rays) {
  ProjectedStroke out;
  if (rays.empty()) throw ModelError("the stroke is empty");
  std::vector<std::optional<RayHit>> hits;
  for (const auto& [origin, dir] : rays) hits.push_back(ray_cast(mesh, origin, dir));
  const auto& middle = hits[hits.size() / 2];
  if (!middle) throw ModelError("the stroke's midpoint is off the model: no surface to draw on");
  out.surface = middle->surface;
  for (const auto& h : hits) {
    if (h) out.points.push_back(h->point);
    else ++out.missed;
  }
  return out;
}

}  // namespace hexpen::core
