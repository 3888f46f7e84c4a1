#pragma once
// Swapping the edge two quads share (Cubit's and Kinney's quad clean-up "edge rotation"): the two
// make a hexagon, and either of its two other long diagonals splits it into two other quads.
// Round the worst quads of a planar mesh, each such swap is tried with the nodes near it smoothed
// again, and the one that lifts the mesh's worst quads most is kept; where none does, the best
// pair of swaps in turn that does (the first making way for the second); until nothing lifts
// them. Paving leaves quads a swap mends where no node move can: a cut passing 0.01 from a
// corner of the brick leaves a side 0.01 long in two intervals at a 45-degree tip, which Gmsh's
// quads split between a ribbon along one side and a quad of 0.45 (bench/random_cuts, slanted,
// seed 1 trial 77).
#include <array>
#include <optional>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hexpen::core {

// The hexagon round quads q and r, which share the edge from u to w (u before w in q): w, then q's
// other two corners, u, then r's, so that it turns as they do; nothing when they share more or
// less than that edge.
std::optional<std::array<int, 6>> quads_hexagon(const std::array<int, 4>& q, const std::array<int, 4>& r, int u, int w);

// The hexagon `h` split into two quads, turning as it does, along its diagonal from corner k to
// corner k + 3 (k = 1 or 2: 0 gives back the two it came from).
std::array<std::array<int, 4>, 2> split_hexagon(const std::array<int, 6>& h, int k);

// Swaps edges round the quads under `below` (scaled Jacobian about `normal`) while a swap lifts
// the worst (their qualities compared worst first, one by one), and while the worst is under
// `pairs_below`, a pair of swaps round the quads under that; 8 swaps at most. `fixed[i]`: node i
// stays (the boundary). Nodes are moved only by smoothing (core/quad_smoothing.hpp). Returns how
// many edges it swapped.
int swap_edges_round_worst_quads(std::vector<MeshPoint>& nodes, std::vector<std::array<int, 4>>& quads,
                                 const std::vector<bool>& fixed, const MeshPoint& normal, double below, double pairs_below);

}  // namespace hexpen::core
