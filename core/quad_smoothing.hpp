#pragma once
// Smoothing of a planar quad mesh that never lowers its minimum quality: each free node tries the
// mean of its edge neighbours (Laplacian), the mean of the corners of the quads around it, and
// halfway to each, then searches the plane around the best of them (compass steps from a fifth of
// its edges' length, halved down to 1 %), and takes the place that raises the quads around it most
// (each by its least and its mean corner sine, half and half) without making their worst corner
// worse. Swept along the plane's normal, a quad's corners are its hexes' corners, so this is what
// raises the swept mesh's scaled Jacobian.
#include <array>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hexpen::core {

// The quad's scaled Jacobian about `normal`: the least sine of its four corner angles, negative
// where a corner turns the wrong way.
double quad_scaled_jacobian(const std::array<MeshPoint, 4>& corners, const MeshPoint& normal);

// Reverses the quads that turn against the others about `normal` (Gmsh's recombined quads may
// come either way round), so that quality and smoothing see every quad the same way round.
void orient_planar_quads(const std::vector<MeshPoint>& nodes, std::vector<std::array<int, 4>>& quads,
                         const MeshPoint& normal);

// A quad whose shortest edge over its longest is under this is thin: smoothing never thins a
// quad under it (quad_smoothing.cpp), and a face's candidate meshes with one rank below those
// without (sweep_mesher.cpp, planar_face_mesh).
constexpr double kThinQuadEdgeRatio = 0.02;

struct QuadQuality {
  double min = 1, mean = 0;
  double edge_ratio_min = 1;  // the least of each quad's shortest edge over its longest
};

// Each quad's quad_scaled_jacobian about `normal` or its opposite, whichever most quads turn about.
std::vector<double> planar_quad_qualities(const std::vector<MeshPoint>& nodes, const std::vector<std::array<int, 4>>& quads,
                                          const MeshPoint& normal);

// Worst and mean of those, and the least edge ratio.
QuadQuality planar_quad_quality(const std::vector<MeshPoint>& nodes, const std::vector<std::array<int, 4>>& quads,
                                const MeshPoint& normal);

// Each node's neighbours along the quads' edges, each once, in increasing order.
std::vector<std::vector<int>> edge_neighbours(std::size_t node_count, const std::vector<std::array<int, 4>>& quads);

// Each node's quads (their indices), in increasing order.
std::vector<std::vector<int>> quads_at(std::size_t node_count, const std::vector<std::array<int, 4>>& quads);

// Where a sweep drops the quads' nodes: along `along` onto the plane of unit `normal` at
// `offset` (normal . p = offset), slanted to the sweep. The hexes there are as square as the
// dropped quads' corners times the cosine between the plane's normal and the sweep.
struct DropOntoPlane {
  MeshPoint along{}, normal{};
  double offset = 0;
};

// Where `p` lands, dropped so.
MeshPoint dropped(const DropOntoPlane& drop, const MeshPoint& p);

// `fixed[i]`: node i stays (boundary nodes). With `dropped`, each quad counts as the worse of
// itself and its dropped image (that cosine times its corners' sines), so that the quads are
// placed for the hexes at both ends of a sweep onto a slanted plane. Returns the number of
// moves accepted.
int smooth_planar_quads(std::vector<MeshPoint>& nodes, const std::vector<std::array<int, 4>>& quads,
                        const std::vector<bool>& fixed, const MeshPoint& normal, int passes = 15,
                        const DropOntoPlane* dropped = nullptr);

}  // namespace hexpen::core
