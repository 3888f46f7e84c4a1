#include "core/hex_smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "core/hex_quality.hpp"

namespace hexpen::core {

int smooth_hexes(std::vector<MeshPoint>& nodes, const std::vector<Hex>& hexes, const std::vector<NodeFreedom>& freedom,
                 double threshold, std::vector<double>& q, int passes) {
  std::vector<std::vector<int>> around(nodes.size());  // node -> the hexes using it
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (int k : hexes[h]) around[k].push_back(int(h));
  auto quality = [&](int h) {
    std::array<MeshPoint, 8> corners;
    for (int c = 0; c < 8; ++c) corners[c] = nodes[hexes[h][c]];
    return hex_scaled_jacobian(corners);
  };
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
  // Each node's neighbours along the hexes' edges, and its shortest edge before any move: the
  // scaled Jacobian does not see an edge's length, and a node searched on would walk up to a
  // neighbour (two nodes 3e-12 apart on i02o_m2's pocket floor, their hexes "0.695"). No edge
  // of a moved node gets shorter than half that.
  static constexpr int kEdgeNeighbours[8][3] = {{1, 3, 4}, {0, 2, 5}, {1, 3, 6}, {0, 2, 7}, {0, 5, 7}, {1, 4, 6}, {2, 5, 7}, {3, 4, 6}};
  std::vector<std::vector<int>> along_edges(nodes.size());
  for (const auto& hex : hexes)
    for (int c = 0; c < 8; ++c)
      for (int e : kEdgeNeighbours[c]) along_edges[hex[c]].push_back(hex[e]);
  auto shortest_edge = [&](int k) {
    double shortest = 1e300;
    for (int j : along_edges[k]) shortest = std::min(shortest, std::hypot(nodes[j][0] - nodes[k][0], nodes[j][1] - nodes[k][1], nodes[j][2] - nodes[k][2]));
    return shortest;
  };
  std::vector<double> least_edge(nodes.size(), 0);
  for (std::size_t k = 0; k < nodes.size(); ++k)
    if (freedom[k].count > 0 && !along_edges[k].empty()) least_edge[k] = 0.5 * shortest_edge(int(k));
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
      // The search's first step: a third of the node's shortest edge now.
      const double shortest = shortest_edge(k);
      if (!(shortest > 0) || shortest == 1e300) continue;
      double best = worst_around(k);
      const double first_step = shortest / 3;
      for (double step = first_step; step > first_step * 1e-3;) {
        bool better = false;
        for (int d = 0; d < freedom[k].count; ++d)
          for (double sign : {1.0, -1.0}) {
            const MeshPoint here = nodes[k];
            for (int c = 0; c < 3; ++c) nodes[k][c] = here[c] + sign * step * freedom[k].along[d][c];
            const double worst = shortest_edge(k) < least_edge[k] ? -2 : worst_around(k);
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
