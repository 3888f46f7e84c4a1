#pragma once
#include "core/model.hpp"
#include "core/triangle_mesh.hpp"

namespace hexpen::core {

// Triangulates every face with OCCT's incremental mesher. `deflection` is the largest distance
// between the triangles and the true surface, in mm; the curves are polylines within it too.
TriangleMesh tessellate(const Model& model, double deflection = 0.1);

}  // namespace hexpen::core
