#pragma once
// Private to core/: the ring scheme for a planar face with one hole bounded by a single closed
// curve (a plate or a block's end with a round hole): the outline's boundary nodes (each edge
// split by edge_intervals) are matched one to one with as many nodes spaced evenly round the
// hole, turned so that matched nodes lie nearest each other, and joined by straight rows of
// nodes: an O-grid, every interior node regular, where a free quad mesh puts irregular ones.
#include <TopoDS_Face.hxx>

#include <optional>

#include "core/quad_mesher.hpp"

namespace hexpen::core {

// Nothing when the face has no hole, more than one, a hole of several curves, or a ring whose
// rows would cross the hole. `outline`: the outline's nodes when they are given (another ring's
// hole nodes, the ring round it), else spaced by `intervals`.
std::optional<QuadMesh> ring_face_mesh(const TopoDS_Face& face, const Intervals& intervals, const WireNodes* outline = nullptr);

}  // namespace hexpen::core
