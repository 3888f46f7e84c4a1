#include "pen/pick_entity.hpp"

#include <cmath>
#include <limits>

#include "core/ray_cast.hpp"

namespace hexpen::pen {
namespace {

Eigen::Vector3d point(const std::array<float, 3>& p) { return {p[0], p[1], p[2]}; }

// Distance in pixels from (px, py) to the screen segment a-b.
double pixel_distance(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).norm();
}

}  // namespace

std::optional<PickedEntity> pick_entity(const core::TriangleMesh& mesh, const Camera& camera, int width, int height,
                                        double px, double py, double tolerance_px) {
  if (!std::isfinite(px) || !std::isfinite(py) || width <= 0 || height <= 0) return std::nullopt;
  const Ray ray = camera.ray_through(px, py, width, height);
  const auto hit = core::ray_cast(mesh, {ray.origin.x(), ray.origin.y(), ray.origin.z()},
                                  {ray.direction.x(), ray.direction.y(), ray.direction.z()});
  // Anything farther than the surface under the pixel (plus a little, for the surface's own
  // edges) is hidden.
  const double visible_to = hit ? hit->distance * 1.01 + 1e-6 * camera.distance : std::numeric_limits<double>::max();
  auto visible = [&](const Eigen::Vector3d& p) { return (p - ray.origin).dot(ray.direction) <= visible_to; };
  const Eigen::Vector2d q(px, py);
  auto on_screen = [&](const Eigen::Vector3d& p) {
    const auto s = camera.project(p, width, height);
    return Eigen::Vector2d(s.x(), s.y());
  };

  std::optional<PickedEntity> best;
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector3d p = point(v.point);
    const double d = (on_screen(p) - q).norm();
    if (d <= tolerance_px && visible(p) && (!best || d < best->distance_px)) best = PickedEntity{"vertex", v.vertex_id, d};
  }
  if (best) return best;
  for (const auto& c : mesh.curves)
    for (std::size_t i = 1; i < c.points.size(); ++i) {
      const Eigen::Vector3d a = point(c.points[i - 1]), b = point(c.points[i]);
      const double d = pixel_distance(q, on_screen(a), on_screen(b));
      if (d <= tolerance_px && (visible(a) || visible(b)) && (!best || d < best->distance_px))
        best = PickedEntity{"curve", c.curve_id, d};
    }
  if (best) return best;
  if (hit) return PickedEntity{"surface", hit->surface, 0};
  return std::nullopt;
}

}  // namespace hexpen::pen
