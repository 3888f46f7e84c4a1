#pragma once
// Drawing on the model: rays from the viewer (render's Camera makes them from screen points)
// against the model's triangulation, and a projected stroke as a 3D polyline on a surface.
#include <array>
#include <optional>
#include <vector>

#include "core/triangle_mesh.hpp"
#include "core/webcut.hpp"  // Point3, Polyline

namespace hexpen::core {

struct RayHit {
  Point3 point{};
  int surface = 0;       // surface ID of the triangle hit
  double distance = 0;   // along the ray
};

// The nearest hit of the ray (origin, unit direction) on the triangulation (Moller-Trumbore).
std::optional<RayHit> ray_cast(const TriangleMesh& mesh, const Point3& origin, const Point3& direction);

struct ProjectedStroke {
  Polyline points;      // the hits, in stroke order
  int surface = 0;      // the target surface: the one under the stroke's midpoint
  std::size_t missed = 0;  // rays that hit nothing (off the model)
};

// Casts one ray per stroke point; the stroke's midpoint picks the target surface, as the seeds
// do. Throws ModelError when the midpoint misses the model.
ProjectedStroke project_stroke(const TriangleMesh& mesh, const std::vector<std::pair<Point3, Point3>>& rays);

}  // namespace hexpen::core
