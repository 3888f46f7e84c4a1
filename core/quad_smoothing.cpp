#include "core/quad_smoothing.hpp"

#include <algorithm>
#include <cmath>

namespace hexpen::core {

namespace {

// The sines of the quad's corner angles about `n` (corner i between its edges to corners i - 1 and
// i + 1), negative where a corner turns the wrong way, 0 where one of its edges has no length;
// and, given `edge_ratio`, its shortest edge over its longest there.
std::array<double, 4> corner_sines(const std::array<MeshPoint, 4>& q, const MeshPoint& n, double* edge_ratio = nullptr) {
  // Edge i runs from corner i to corner i + 1; corner i's sine is edge i-1 reversed across edge i.
  double e[4][3], length[4];
  for (int i = 0; i < 4; ++i) {
    for (int c = 0; c < 3; ++c) e[i][c] = q[(i + 1) % 4][c] - q[i][c];
    length[i] = std::sqrt(e[i][0] * e[i][0] + e[i][1] * e[i][1] + e[i][2] * e[i][2]);
  }
  if (edge_ratio) {
    const auto [shortest, longest] = std::minmax({length[0], length[1], length[2], length[3]});
    *edge_ratio = longest > 0 ? shortest / longest : 0;
  }
  std::array<double, 4> sines{};
  for (int i = 0; i < 4; ++i) {
    const double *a = e[i], *b = e[(i + 3) % 4];  // next - at, and at - prev (so b is reversed)
    if (!(length[i] > 0 && length[(i + 3) % 4] > 0)) continue;
    // (a x -b) . n = (b x a) . n
    const double cross = (b[1] * a[2] - b[2] * a[1]) * n[0] + (b[2] * a[0] - b[0] * a[2]) * n[1] + (b[0] * a[1] - b[1] * a[0]) * n[2];
    sines[i] = cross / (length[i] * length[(i + 3) % 4]);
  }
  return sines;
}

}  // namespace

double quad_scaled_jacobian(const std::array<MeshPoint, 4>& q, const MeshPoint& n) {
  const auto sines = corner_sines(q, n);
  return std::min(1.0, *std::min_element(sines.begin(), sines.end()));
}

namespace {

constexpr double kSquareEnough = 0.99;  // worst corner sine above which a node skips the search
// Worst corner sine under which a node's move must lift it, before anything else: against raising
// the quads' quality together everywhere, bench/mesh_quality's worst hexes rise (the shared nut
// 0.787 -> 0.850, mal_vis 0.769 -> 0.846, the pump cover 0.764 -> 0.844) for a mean 0.002 lower
// at most; lifting the worst everywhere (1) lowers the means by up to 0.012.
constexpr double kLiftFirst = 0.85;
// A quad's shortest edge over its longest, under which no move may make it thinner: kThinFloor, or
// kThinShare of what it was before smoothing where that is less (a strip narrower than the size
// is thin from the start, and squaring its corners thins it a little). The corner sines cannot
// see a quad's length: smoothing squeezed rows of quads round i06o_m6's bores into ribbons of
// square corners, their hexes rated 1 with an edge a thousandth of the others (bench/mesh_quality's
// "thin" column: 945 such hexes, 0 with the floor; the hex-weighted mean 0.9564 -> 0.9562).
constexpr double kThinFloor = kThinQuadEdgeRatio, kThinShare = 0.5;

// `normal` or its opposite, whichever most of the quads turn about: it decides their quality's sign.
MeshPoint turning_normal(const std::vector<MeshPoint>& nodes, const std::vector<std::array<int, 4>>& quads,
                         const MeshPoint& normal) {
  double turn = 0;
  for (const auto& q : quads)
    turn += quad_scaled_jacobian({nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]}, normal);
  return turn >= 0 ? normal : MeshPoint{-normal[0], -normal[1], -normal[2]};
}

}  // namespace

void orient_planar_quads(const std::vector<MeshPoint>& nodes, std::vector<std::array<int, 4>>& quads,
                         const MeshPoint& normal) {
  // Twice the signed area about `normal`: the cross product of the diagonals.
  auto turn = [&](const std::array<int, 4>& q) {
    const auto &a = nodes[q[0]], &b = nodes[q[1]], &c = nodes[q[2]], &d = nodes[q[3]];
    const double u[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]}, v[3] = {d[0] - b[0], d[1] - b[1], d[2] - b[2]};
    return (u[1] * v[2] - u[2] * v[1]) * normal[0] + (u[2] * v[0] - u[0] * v[2]) * normal[1] +
           (u[0] * v[1] - u[1] * v[0]) * normal[2];
  };
  double total = 0;
  for (const auto& q : quads) total += turn(q);
  for (auto& q : quads)
    if (turn(q) * total < 0) std::swap(q[1], q[3]);
}

std::vector<double> planar_quad_qualities(const std::vector<MeshPoint>& nodes, const std::vector<std::array<int, 4>>& quads,
                                          const MeshPoint& normal) {
  const MeshPoint n = turning_normal(nodes, quads, normal);
  std::vector<double> each;
  for (const auto& q : quads) each.push_back(quad_scaled_jacobian({nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]}, n));
  return each;
}

QuadQuality planar_quad_quality(const std::vector<MeshPoint>& nodes, const std::vector<std::array<int, 4>>& quads,
                                const MeshPoint& normal) {
  QuadQuality quality;
  for (const double sj : planar_quad_qualities(nodes, quads, normal)) {
    quality.min = std::min(quality.min, sj);
    quality.mean += sj / quads.size();
  }
  for (const auto& q : quads) {
    double ratio = 1;
    corner_sines({nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]}, normal, &ratio);
    quality.edge_ratio_min = std::min(quality.edge_ratio_min, ratio);
  }
  return quality;
}

std::vector<std::vector<int>> edge_neighbours(std::size_t node_count, const std::vector<std::array<int, 4>>& quads) {
  std::vector<std::vector<int>> neighbours(node_count);
  for (const auto& q : quads)
    for (int c = 0; c < 4; ++c) neighbours[q[c]].push_back(q[(c + 1) % 4]), neighbours[q[(c + 1) % 4]].push_back(q[c]);
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return neighbours;
}

std::vector<std::vector<int>> quads_at(std::size_t node_count, const std::vector<std::array<int, 4>>& quads) {
  std::vector<std::vector<int>> at(node_count);
  for (std::size_t q = 0; q < quads.size(); ++q)
    for (int k : quads[q]) at[k].push_back(int(q));
  return at;
}

MeshPoint dropped(const DropOntoPlane& drop, const MeshPoint& p) {
  const auto& [a, m, offset] = drop;
  const double s = (offset - (m[0] * p[0] + m[1] * p[1] + m[2] * p[2])) / (m[0] * a[0] + m[1] * a[1] + m[2] * a[2]);
  return MeshPoint{p[0] + s * a[0], p[1] + s * a[1], p[2] + s * a[2]};
}

int smooth_planar_quads(std::vector<MeshPoint>& nodes, const std::vector<std::array<int, 4>>& quads,
                        const std::vector<bool>& fixed, const MeshPoint& normal, int passes, const DropOntoPlane* dropped) {
  const MeshPoint n = turning_normal(nodes, quads, normal);
  // The dropped image's quality: its sines about the end plane's normal turned as the quads are
  // (a drop along the sweep keeps their turn about it), times the cosine.
  MeshPoint end_normal{};
  double cosine = 0;
  if (dropped) {
    const auto& [a, m, offset] = *dropped;
    const double along_m = a[0] * m[0] + a[1] * m[1] + a[2] * m[2], along_n = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
    const double sign = along_m * along_n < 0 ? -1 : 1;
    end_normal = {sign * m[0], sign * m[1], sign * m[2]};
    cosine = std::abs(along_m) / std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  }
  // The best a dropped image can be is the cosine: the thresholds scale with it.
  const double lift_first = kLiftFirst * (dropped ? cosine : 1), square_enough = kSquareEnough * (dropped ? cosine : 1);
  auto drop = [&](const MeshPoint& p) { return hexpen::core::dropped(*dropped, p); };

  std::vector<std::vector<int>> around(nodes.size());
  for (int qi = 0; qi < int(quads.size()); ++qi)
    for (int c = 0; c < 4; ++c) around[quads[qi][c]].push_back(qi);
  const auto neighbours = edge_neighbours(nodes.size(), quads);
  // The worst quality of the quads around a node, and what the search raises: each quad's least
  // corner sine (its quality) and its mean corner sine, half and half. The least alone is flat
  // where a move squares a quad's other corners, so a node beside a fair quad had nothing to
  // gain; the mean pulls all four corners square (with kLiftFirst, bench/mesh_quality's mean
  // over its 14 cases 0.9552 -> 0.9573, i01o_m1 0.948 -> 0.951 and its worst 0.523 -> 0.607).
  // Each quad's shortest edge over its longest, and whether it is turned over (those may pass through anything on
  // their way back), as of the last accepted move.
  std::vector<double> ratio(quads.size());
  std::vector<char> turned(quads.size());
  auto refresh = [&](int qi) {
    const auto& q = quads[qi];
    const std::array<MeshPoint, 4> corners{nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]};
    const auto sines = corner_sines(corners, n, &ratio[qi]);
    turned[qi] = *std::min_element(sines.begin(), sines.end()) <= 0;
  };
  for (int qi = 0; qi < int(quads.size()); ++qi) refresh(qi);
  std::vector<double> floor_of(quads.size());
  for (int qi = 0; qi < int(quads.size()); ++qi) floor_of[qi] = std::min(kThinFloor, kThinShare * ratio[qi]);
  struct Score {
    double worst, sum;
    bool thinned = false;  // some quad around is made thinner than it was, and under its floor
  };
  // Scoring stops at the first quad whose least sine falls under `floor` (the place cannot be
  // better then), leaving the worst under it.
  auto score = [&](int node, double floor = -2) {
    Score s{1, 0};
    for (int qi : around[node]) {
      const auto& q = quads[qi];
      const std::array<MeshPoint, 4> corners{nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]};
      double r = 0;  // shortest edge over longest
      const auto sines = corner_sines(corners, n, &r);
      double least = std::min(1.0, *std::min_element(sines.begin(), sines.end()));
      double mean = (sines[0] + sines[1] + sines[2] + sines[3]) / 4;
      if (dropped) {
        const auto image = corner_sines({drop(corners[0]), drop(corners[1]), drop(corners[2]), drop(corners[3])}, end_normal);
        least = std::min(least, cosine * *std::min_element(image.begin(), image.end()));
        mean = (mean + cosine * (image[0] + image[1] + image[2] + image[3]) / 4) / 2;
      }
      s.worst = std::min(s.worst, least);
      if (least < floor) break;
      if (!turned[qi] && r < floor_of[qi] && r < ratio[qi] - 1e-12) {
        s.thinned = true;
        break;
      }
      s.sum += (least + mean) / 2;
    }
    return s;
  };
  // Two unit directions in the plane, for the compass search.
  MeshPoint u = std::abs(n[0]) < 0.9 ? MeshPoint{0, n[2], -n[1]} : MeshPoint{-n[2], 0, n[0]};
  {
    const double l = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (auto& x : u) x /= l;
  }
  const MeshPoint v{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
  int accepted = 0;
  // A node is searched again only when it or a node of its quads moved since its last search:
  // from the same places the search finds the same place, so skipping it changes nothing.
  std::vector<char> stale(nodes.size(), 1);
  auto moved_at = [&](int i) {
    for (int qi : around[i]) {
      for (int j : quads[qi]) stale[j] = 1;
      refresh(qi);
    }
  };
  for (int pass = 0; pass < passes; ++pass) {
    int moved = 0;
    for (int i = 0; i < int(nodes.size()); ++i) {
      if (fixed[i] || neighbours[i].empty() || !stale[i]) continue;
      stale[i] = 0;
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
      MeshPoint best = old;
      Score best_score = score(i);
      const double worst_before = best_score.worst;
      // A place is better, never lowering the worst quad around the node, when it lifts that
      // quad while it is under kLiftFirst, else when it raises their quality together.
      auto better = [&](const Score& a, const Score& b) {
        if (a.worst < worst_before || a.thinned) return false;
        if (b.worst < lift_first && std::abs(a.worst - b.worst) > 1e-12) return a.worst > b.worst;
        return a.sum > b.sum + 1e-12;
      };
      auto try_at = [&](const MeshPoint& p) {
        nodes[i] = p;
        // Under the floor a place loses whatever the other quads give: under the worst before,
        // or, while lifting the worst, under the best place's worst.
        const double floor = best_score.worst < lift_first ? std::max(worst_before, best_score.worst - 1e-12) : worst_before;
        const Score s = score(i, floor);
        if (!better(s, best_score)) return false;
        best = p, best_score = s;
        return true;
      };
      for (const MeshPoint& target : {mean, corners})
        for (double step : {1.0, 0.5})
          try_at({old[0] + step * (target[0] - old[0]), old[1] + step * (target[1] - old[1]), old[2] + step * (target[2] - old[2])});
      // Then a compass search in the plane from the best so far, halving the step; not where
      // every quad around is already square to within 1 % (most of a regular mesh).
      if (best_score.worst >= square_enough) {
        nodes[i] = best;
        if (best != old) ++moved, moved_at(i);
        continue;
      }
      double reach = 0;
      for (int j : neighbours[i])
        reach += std::sqrt((nodes[j][0] - old[0]) * (nodes[j][0] - old[0]) + (nodes[j][1] - old[1]) * (nodes[j][1] - old[1]) +
                           (nodes[j][2] - old[2]) * (nodes[j][2] - old[2]));
      reach /= neighbours[i].size();
      for (double step = 0.2 * reach; step > 0.01 * reach; step /= 2)
        for (int moves = 0; moves < 20; ++moves) {
          bool improved = false;
          for (const auto& dir : {u, v})
            for (double sign : {1.0, -1.0})
              improved |= try_at({best[0] + sign * step * dir[0], best[1] + sign * step * dir[1], best[2] + sign * step * dir[2]});
          if (!improved) break;
        }
      nodes[i] = best;
      if (best != old) ++moved, moved_at(i);
    }
    accepted += moved;
    if (moved == 0) break;
  }
  return accepted;
}

}  // namespace hexpen::core
