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

}  // namespace hexpen::core
