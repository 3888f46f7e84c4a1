#include "core/hex_quality.hpp"

#include <algorithm>
#include <cmath>

namespace hexpen::core {
namespace {

using V = MeshPoint;
V sub(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V add(const V& a, const V& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
double norm(const V& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
double det(const V& a, const V& b, const V& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// Normalised triple product; 0 when a vector vanishes (Verdict's degenerate case).
double normalised(const V& a, const V& b, const V& c) {
  const double l = norm(a) * norm(b) * norm(c);
  return l > 0 ? det(a, b, c) / l : 0;
}

// Each corner's three neighbours, in the order that makes a unit cube's frame right-handed.
constexpr int kNeighbours[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                   {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};

}  // namespace

std::array<int, 4> hex_side_nodes(const Hex& h, int side) {
  // Exodus II hex sides: 1 (0 1 5 4), 2 (1 2 6 5), 3 (2 3 7 6), 4 (0 4 7 3), 5 (0 3 2 1), 6 (4 5 6 7).
  static constexpr int kSides[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {0, 4, 7, 3}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  return {h[kSides[side][0]], h[kSides[side][1]], h[kSides[side][2]], h[kSides[side][3]]};
}

double hex_scaled_jacobian(const std::array<MeshPoint, 8>& p) {
  double sj = 1;
  for (int i = 0; i < 8; ++i) {
    const auto& n = kNeighbours[i];
    sj = std::min(sj, normalised(sub(p[n[0]], p[i]), sub(p[n[1]], p[i]), sub(p[n[2]], p[i])));
  }
  const V x1 = add(add(sub(p[1], p[0]), sub(p[2], p[3])), add(sub(p[5], p[4]), sub(p[6], p[7])));
  const V x2 = add(add(sub(p[3], p[0]), sub(p[2], p[1])), add(sub(p[7], p[4]), sub(p[6], p[5])));
  const V x3 = add(add(sub(p[4], p[0]), sub(p[5], p[1])), add(sub(p[6], p[2]), sub(p[7], p[3])));
  sj = std::min(sj, normalised(x1, x2, x3));
  return std::clamp(sj, -1.0, 1.0);
}

double hex_scaled_jacobian(const HexMesh& mesh, int hex) {
  std::array<MeshPoint, 8> corners;
  for (int i = 0; i < 8; ++i) corners[i] = mesh.nodes[mesh.hexes[hex][i]];
  return hex_scaled_jacobian(corners);
}

QualitySummary summarise_quality(const std::vector<double>& sj) {
  QualitySummary q;
  q.hexes = sj.size();
  if (sj.empty()) return q;
  q.min = 1;
  double sum = 0;
  std::size_t low2 = 0, low5 = 0;
  for (double v : sj) {
    q.min = std::min(q.min, v);
    sum += v;
    low2 += v < 0.2, low5 += v < 0.5;
    ++q.histogram[std::clamp(int(std::floor((v + 1) * 10)), 0, 19)];
  }
  q.mean = sum / sj.size();
  q.below_0_2 = double(low2) / sj.size();
  q.below_0_5 = double(low5) / sj.size();
  return q;
}

double hex_edge_ratio(const std::array<MeshPoint, 8>& p) {
  constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  double shortest = INFINITY, longest = 0;
  for (const auto& e : kEdges) {
    const double l = norm(sub(p[e[1]], p[e[0]]));
    shortest = std::min(shortest, l), longest = std::max(longest, l);
  }
  return longest > 0 ? shortest / longest : 0;
}

EdgeRatioSummary summarise_edge_ratios(const HexMesh& mesh) {
  EdgeRatioSummary s;
  for (const auto& h : mesh.hexes) {
    std::array<MeshPoint, 8> corners;
    for (int i = 0; i < 8; ++i) corners[i] = mesh.nodes[h[i]];
    const double r = hex_edge_ratio(corners);
    s.min = std::min(s.min, r), s.thin += r < kThinEdgeRatio;
  }
  return s;
}

WorstHex worst_hex(const HexMesh& mesh, const std::vector<double>& scaled_jacobians, const MeshBlock* block) {
  WorstHex w;
  auto consider = [&](const MeshBlock& b) {
    for (int h : b.hexes)
      if (w.hex < 0 || scaled_jacobians[h] < w.scaled_jacobian) w.hex = h, w.volume_id = b.volume_id, w.scaled_jacobian = scaled_jacobians[h];
  };
  if (block) {
    consider(*block);
  } else {
    for (const auto& b : mesh.blocks) consider(b);
  }
  if (w.hex >= 0)
    for (int n : mesh.hexes[w.hex])
      for (int c = 0; c < 3; ++c) w.centre[c] += mesh.nodes[n][c] / 8;
  return w;
}

}  // namespace hexpen::core
