#pragma once
// Hex quality: the scaled Jacobian as Verdict defines it (the minimum over the 8 corners and
// the centre of the normalised triple product of the edge or principal-axis vectors; 1 for a
// unit cube, -1 for an inverted one, 0 for a degenerate corner), and its summary.
#include <array>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hexpen::core {

double hex_scaled_jacobian(const std::array<MeshPoint, 8>& corners);
double hex_scaled_jacobian(const HexMesh& mesh, int hex);

struct QualitySummary {
  std::size_t hexes = 0;
  double min = 0, mean = 0;
  double below_0_2 = 0, below_0_5 = 0;  // fractions of hexes
  std::array<int, 20> histogram{};      // counts in bins of 0.1 from -1 to 1
};

QualitySummary summarise_quality(const std::vector<double>& scaled_jacobians);

// A hex's shortest edge over its longest (of its 12): what the scaled Jacobian does not see (a
// box 1 x 1 x 0.005 rates 1 and is no use to an FE solver); 0 when every edge vanishes.
double hex_edge_ratio(const std::array<MeshPoint, 8>& corners);

// A hex is thin when its edge ratio is under this (as bench/msh_check counts them).
constexpr double kThinEdgeRatio = 0.01;

struct EdgeRatioSummary {
  double min = 1;          // the least edge ratio, 1 for no hexes
  std::size_t thin = 0;    // hexes under kThinEdgeRatio
};

EdgeRatioSummary summarise_edge_ratios(const HexMesh& mesh);

// Where the worst hex is, for the user to find it: the least of `scaled_jacobians` (one per hex
// of `mesh`) over `block`'s hexes, or over every block's when `block` is null; hex -1 when there
// are none.
struct WorstHex {
  int hex = -1, volume_id = 0;
  double scaled_jacobian = 1;
  MeshPoint centre{};  // the mean of its corners
};

WorstHex worst_hex(const HexMesh& mesh, const std::vector<double>& scaled_jacobians, const MeshBlock* block = nullptr);

}  // namespace hexpen::core
