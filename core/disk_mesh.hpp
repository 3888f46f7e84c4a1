#pragma once
// Private to core/: the circle scheme (Cubit's "circle") for a planar face bounded by one closed
// outline and no hole (a rod's or a bolt's round end): a block of a x b quads in the middle and
// rows of quads round it out to the outline, each outline node (each edge split by
// edge_intervals) joined to a node of the block's rim. Only the block's four corners are
// irregular (three quads round each), where a free quad mesh of a disk has many.
#include <TopoDS_Face.hxx>

#include <optional>

#include "core/quad_mesher.hpp"

namespace hexpen::core {

// Smoothed (core/quad_smoothing.hpp). Nothing when the face has a hole, its outline fewer than
// eight nodes, or the rows would cross (an outline the centre cannot see all round).
std::optional<QuadMesh> disk_face_mesh(const TopoDS_Face& face, const Intervals& intervals);

// The same with the outline's nodes given, in order round it (the hole nodes of a ring meshed
// round the face, so that the two meshes share them).
std::optional<QuadMesh> disk_face_mesh(const TopoDS_Face& face, double size, const WireNodes& outline);

}  // namespace hexpen::core
