#include "core/quad_smoothing.hpp"

#include <algorithm>
#include <cmath>

namespace hexpen::core {
namespace {

double corner(const MeshPoint& prev, const MeshPoint& at, const MeshPoint& next, const MeshPoint& n) {
  const double a[3] = {next[0] - at[0], next[1] - at[1], next[2] - at[2]};
  const double b[3] = {prev[0] - at[0], prev[1] - at[1], prev[2] - at[2]};
  const double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  return la > 0 && lb > 0 ? (c[0] * n[0] + c[1] * n[1] + c[2] * n[2]) / (la * lb) : 0;
}

}  // namespace

double quad_scaled_jacobian(const std::array<MeshPoint, 4>& q, const MeshPoint& n) {
  double m = 1;
  for (int i = 0; i < 4; ++i) m = std::min(m, corner(q[(i + 3) % 4], q[i], q[(i + 1) % 4], n));
  return m;
}

int smooth_planar_quads(std::vector<MeshPoint>& nodes, const std::vector<std::array<int, 4>>& quads,
                        const std::vector<bool>& fixed, const MeshPoint& normal, int passes) {
  // The orientation of the quads about `normal` decides the sign of their quality.
  double turn = 0;
  for (const auto& q : quads)
    turn += quad_scaled_jacobian({nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]}, normal);
  const MeshPoint n = turn >= 0 ? normal : MeshPoint{-normal[0], -normal[1], -normal[2]};

  std::vector<std::vector<int>> around(nodes.size()), neighbours(nodes.size());
  for (int qi = 0; qi < int(quads.size()); ++qi)
    for (int c = 0; c < 4; ++c) {
      const int a = quads[qi][c], b = quads[qi][(c + 1) % 4];
      around[a].push_back(qi);
      neighbours[a].push_back(b), neighbours[b].push_back(a);
    }
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  auto worst = [&](int node) {
    double m = 1;
    for (int qi : around[node]) {
      const auto& q = quads[qi];
      m = std::min(m, quad_scaled_jacobian({nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]}, n));
    }
    return m;
  };
  auto total = [&](int node) {
    double sum = 0;
    for (int qi : around[node]) {
      const auto& q = quads[qi];
      sum += quad_scaled_jacobian({nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]}, n);
    }
    return sum;
  };
  int accepted = 0;
  for (int pass = 0; pass < passes; ++pass) {
    int moved = 0;
    for (int i = 0; i < int(nodes.size()); ++i) {
      if (fixed[i] || neighbours[i].empty()) continue;
      // Candidates: the mean of the edge neighbours (Laplacian), the mean of the corners of the
      // quads around (which pulls towards square quads at irregular nodes), and halfway to each.
      MeshPoint mean{0, 0, 0}, corners{0, 0, 0};
      for (int j : neighbours[i])
        for (int c = 0; c < 3; ++c) mean[c] += nodes[j][c] / neighbours[i].size();
      int count = 0;
      for (int qi : around[i])
        for (int j : quads[qi])
          if (j != i) {
            for (int c = 0; c < 3; ++c) corners[c] += nodes[j][c];
            ++count;
          }
      for (int c = 0; c < 3; ++c) corners[c] /= std::max(1, count);
      const MeshPoint old = nodes[i];
      const double worst_before = worst(i), sum_before = total(i);
      MeshPoint best = old;
      double best_sum = sum_before;
      for (const MeshPoint& target : {mean, corners}) {
        for (double step : {1.0, 0.5}) {
          nodes[i] = {old[0] + step * (target[0] - old[0]), old[1] + step * (target[1] - old[1]),
                      old[2] + step * (target[2] - old[2])};
          const double sum = total(i);
          if (worst(i) >= worst_before && sum > best_sum + 1e-12) best = nodes[i], best_sum = sum;
        }
      }
      nodes[i] = best;
      moved += best != old;
    }
    accepted += moved;
    if (moved == 0) break;
  }
  return accepted;
}

}  // namespace hexpen::core
