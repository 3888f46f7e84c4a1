#pragma once
// Private to core/: the submap scheme for a planar face without holes whose corners are all
// near 90, 180 or 270 degrees (an L, a T, a stepped outline): each vertex is an end (+90 degree
// turn), a side (straight on) or a corner (-90); walking the boundary gives every edge a grid
// direction, and every edge's intervals (core/interval_assignment.hpp) its length in
// grid steps. When opposite directions add up to the same steps, the face is a region of the
// integer grid: its cells are the quads, interior nodes are interpolated along their grid row
// and column from the boundary nodes they meet, so a rectilinear face gets square cells.
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>

#include <optional>
#include <vector>

#include "core/quad_mesher.hpp"

namespace hexpen::core {

// The face's edges round its outline (and the vertex each starts from), each with its grid
// direction 0..3 (+i, +j, -i, -j): the classification alone. Nothing when the face has holes, a
// corner that is not a quarter turn within 30 degrees, or a reversal. It submaps when the
// intervals of direction 0 add up to those of 2, and 1 to 3 (the interval assignment's
// constraints for a source face).
struct SubmapSides {
  std::vector<TopoDS_Edge> edges;
  std::vector<TopoDS_Vertex> starts;
  std::vector<int> direction;
};
std::optional<SubmapSides> submap_sides(const TopoDS_Face& face);

// Nothing when submap_sides gives nothing or the directions' intervals do not balance.
std::optional<QuadMesh> submap_face_mesh(const TopoDS_Face& face, const Intervals& intervals);

}  // namespace hexpen::core
