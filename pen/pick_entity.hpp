#pragma once
// Picking by pointer: the B-rep entity under a pixel, by ID, as the viewer shows it. A vertex
// within the tolerance wins over a curve, a curve over the surface under the pixel; vertices
// and curves hidden behind a surface are not picked. Tolerances are in pixels, so picking feels
// the same at any zoom.
#include <optional>
#include <string>

#include "core/triangle_mesh.hpp"
#include "pen/camera.hpp"

namespace hexpen::pen {

struct PickedEntity {
  std::string kind;  // "vertex", "curve" or "surface"
  int id = 0;
  double distance_px = 0;  // from the pixel to the entity on screen (0 for a surface)
};

std::optional<PickedEntity> pick_entity(const core::TriangleMesh& mesh, const Camera& camera, int width, int height,
                                        double px, double py, double tolerance_px = 6);

}  // namespace hexpen::pen
