#include "core/hex_smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "core/hex_quality.hpp"

namespace hexpen::core {

int smooth_hexes(std::vector<MeshPoint>& nodes, const std::vector<Hex>& hexes, const std::vector<NodeFreedom>& freedom,
                 double threshold, int passes) {
  std::vector<std::vector<int>> around(nodes.size());  // node -> the hexes using it
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (int k : hexes[h]) around[k].push_back(int(h));
  auto quality = [&](int h) {
    std::array<MeshPoint, 8> corners;
    for (int c = 0; c < 8; ++c) corners[c] = nodes[hexes[h][c]];
    return hex_scaled_jacobian(corners);
  };
  std::vector<double> q(hexes.size());
  for (std::size_t h = 0; h < hexes.size(); ++h) q[h] = quality(int(h));
  // The worst hex round node k, or -2 where a hex at or over the threshold would fall under it
  // (a node between a poor hex and good ones lifts the poor one only so far).
  auto worst_around = [&](int k) {
    double worst = 2;
    for (int h : around[k]) {
      const double x = quality(h);
      if (x < std::min(q[h], threshold)) return -2.0;
      worst = std::min(worst, x);
    }
    return worst;
  };
  int moves = 0;
  for (int pass = 0; pass < passes; ++pass) {
    std::vector<int> candidates;
    for (std::size_t h = 0; h < hexes.size(); ++h)
      if (q[h] < threshold)
        for (int k : hexes[h])
          if (freedom[k].count > 0) candidates.push_back(k);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    int moved = 0;
    for (int k : candidates) {
      const MeshPoint start = nodes[k];
      double shortest = 1e300;
      for (int h : around[k])
        for (int j : hexes[h])
          if (j != k)
            shortest = std::min(shortest, std::hypot(nodes[j][0] - start[0], nodes[j][1] - start[1], nodes[j][2] - start[2]));
      if (!(shortest > 0) || shortest == 1e300) continue;
      double best = worst_around(k);
      const double first_step = shortest / 3;
      for (double step = first_step; step > first_step * 1e-3;) {
        bool better = false;
        for (int d = 0; d < freedom[k].count; ++d)
          for (double sign : {1.0, -1.0}) {
            const MeshPoint here = nodes[k];
            for (int c = 0; c < 3; ++c) nodes[k][c] = here[c] + sign * step * freedom[k].along[d][c];
            const double worst = worst_around(k);
            if (worst > best + 1e-12) {
              best = worst, better = true;
            } else {
              nodes[k] = here;
            }
          }
        if (!better) step /= 2;
      }
      if (nodes[k] != start) {
        ++moved;
        for (int h : around[k]) q[h] = quality(h);
      }
    }
    moves += moved;
    if (moved == 0) break;
  }
  return moves;
}

}  // namespace hexpen::core
