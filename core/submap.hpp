#pragma once
// Private to core/: the submap scheme for a planar face without holes whose corners are all
// near 90, 180 or 270 degrees (an L, a T, a stepped outline): each vertex is an end (+90 degree
// turn), a side (straight on) or a corner (-90); walking the boundary gives every edge a grid
// direction, and every edge's intervals (edge_intervals, core/quad_mesher.hpp) its length in
// grid steps. When opposite directions add up to the same steps, the face is a region of the
// integer grid: its cells are the quads, interior nodes are interpolated along their grid row
// and column from the boundary nodes they meet, so a rectilinear face gets square cells.
#include <TopoDS_Face.hxx>

#include <optional>

#include "core/quad_mesher.hpp"

namespace hexpen::core {

// Nothing when the face has holes, a corner that is not a quarter turn within 30 degrees, a
// reversal, or directions whose intervals do not balance.
std::optional<QuadMesh> submap_face_mesh(const TopoDS_Face& face, const Intervals& intervals);

}  // namespace hexpen::core
