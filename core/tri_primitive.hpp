#pragma once
// Private to core/: the triangle scheme (Cubit's "triprimitive") for a planar face of three corners
// (a wedge's end, where a slanted cut takes off a corner): a point inside joined to a node on each
// side, and the three four-sided patches between mapped. Each corner gets one patch, so a corner
// of a degrees gets quads of about a degrees there, where a free mesh of a small triangle gave
// 0.38 at a 45 degree corner.
#include <TopoDS_Face.hxx>

#include <optional>

#include "core/face_outline.hpp"
#include "core/quad_mesher.hpp"

namespace hexpen::core {

// Smoothed (core/quad_smoothing.hpp). A side may be several edges meeting straight on (a
// neighbour's vertex imprinted on it). Nothing when the face is not planar, has a hole or other
// than three corners, or its sides' intervals n0, n1, n2 do not split so (each must be fewer
// than the other two together: n0 + n1 + n2 is even, as every edge's count is).
std::optional<QuadMesh> tri_primitive_face_mesh(const TopoDS_Face& face, const Intervals& intervals);

}  // namespace hexpen::core
