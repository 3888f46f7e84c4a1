#pragma once
// Smoothing of a hex mesh that never lowers its worst scaled Jacobian, after the sweeps: each node
// of a hex under a threshold that may move searches the ways it may move (compass steps from a
// third of its shortest edge, halved down to a thousandth of that) for the place where the worst
// hex round it is best, and moves there only when that worst is better than before and no hex
// round it falls under what it was or under the threshold, whichever is lower. A sweep's
// layers are placed column by column; this is what evens out a hex sheared between two columns
// that its neighbours leave room for (i02o_m2's bore, swept onto the pocket's floor at 45
// degrees: 0.496 -> 0.551).
#include <array>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hexpen::core {

// The ways a node may move: `count` unit directions in `along` (0: it stays; 1: along a line,
// where two planar surfaces meet; 2: within a planar surface; 3: anywhere, inside a volume).
struct NodeFreedom {
  int count = 0;
  std::array<MeshPoint, 3> along{};
};

// Moves nodes of hexes whose scaled Jacobian is under `threshold`, each within its freedom, for
// up to `passes` passes (fewer when one moves none). `quality`: each hex's scaled Jacobian
// (hex_scaled_jacobian, core/hex_quality.hpp), kept current as nodes move. Returns the number of
// moves made.
int smooth_hexes(std::vector<MeshPoint>& nodes, const std::vector<Hex>& hexes, const std::vector<NodeFreedom>& freedom,
                 double threshold, std::vector<double>& quality, int passes = 8);

}  // namespace hexpen::core
