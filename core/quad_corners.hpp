#pragma once
// A boundary corner of a planar quad mesh that two quads share, where one would do: where the
// face turns by less than 120 degrees at a boundary node that two quads share (each with a corner
// of half the angle: a square corner split in two 45-degree ones), the hexagon the two make is
// split along one of its other diagonals, so that one quad takes the whole corner. Paving leaves
// such corners (Gmsh's quads at a corner of i02o_m2's strip, swept into hexes of 0.499).
#include <array>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hexpen::core {

// Turns the quads at each such corner where one of the two is `among` (the quads turning
// consistently, orient_planar_quads in core/quad_smoothing.hpp); `boundary[i]` says whether node
// i lies on the mesh's boundary. The node the two shared is left where it was, for a smoothing
// to place. Returns how many corners it turned.
int undivide_corners(const std::vector<MeshPoint>& nodes, std::vector<std::array<int, 4>>& quads, const std::vector<bool>& boundary,
                     const std::vector<bool>& among);

}  // namespace hexpen::core
