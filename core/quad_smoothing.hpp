#pragma once
// Smoothing of a planar quad mesh that never lowers its minimum quality: each free node tries the
// mean of its edge neighbours (Laplacian), the mean of the corners of the quads around it, and
// halfway to each, and takes the one that raises the quads' summed quality most without making
// their worst corner worse. Swept along the plane's normal, a quad's corners are its hexes' corners,
// so this is what raises the swept mesh's scaled Jacobian.
#include <array>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hexpen::core {

// The quad's scaled Jacobian about `normal`: the least sine of its four corner angles, negative
// where a corner turns the wrong way.
double quad_scaled_jacobian(const std::array<MeshPoint, 4>& corners, const MeshPoint& normal);

// `fixed[i]`: node i stays (boundary nodes). Returns the number of moves accepted.
int smooth_planar_quads(std::vector<MeshPoint>& nodes, const std::vector<std::array<int, 4>>& quads,
                        const std::vector<bool>& fixed, const MeshPoint& normal, int passes = 10);

}  // namespace hexpen::core
