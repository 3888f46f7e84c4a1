#include "core/quad_swaps.hpp"

#include <algorithm>
#include <optional>
#include <set>

#include "core/quad_smoothing.hpp"

namespace hexpen::core {

namespace {

constexpr int kMostSwaps = 8;           // per mesh (a pair counts two)
constexpr double kWorthIt = 1e-3;       // the least change of a quad's quality that counts

using Quads = std::vector<std::array<int, 4>>;

// Whether quality `after` beats `before`: their worst quads, worst first, compared one by one up to
// the first that differs by kWorthIt (so that of two equally bad corners, mending one counts).
bool lifts(std::vector<double> before, std::vector<double> after, double below) {
  std::sort(before.begin(), before.end());
  std::sort(after.begin(), after.end());
  for (std::size_t k = 0; k < before.size() && k < after.size() && (k == 0 || std::min(before[k], after[k]) < below); ++k) {
    if (after[k] > before[k] + kWorthIt) return true;
    if (after[k] < before[k] - kWorthIt) return false;
  }
  return false;
}

// A mesh and each quad's quality about the normal.
struct Swapped {
  Quads quads;
  std::vector<MeshPoint> nodes;
  std::vector<double> quality;
};

// Every swap of an edge of a quad of `mesh` under `below`, each with the nodes round it smoothed again.
std::vector<Swapped> swaps_round_worst_quads(const Swapped& mesh, const std::vector<bool>& fixed, const MeshPoint& normal, double below) {
  const auto& [quads, nodes, quality] = mesh;
  const auto at = quads_at(nodes.size(), quads);
  const auto neighbours = edge_neighbours(nodes.size(), quads);
  auto has_edge = [&](int a, int b) { return std::binary_search(neighbours[a].begin(), neighbours[a].end(), b); };
  std::vector<Swapped> out;
  std::set<std::pair<int, int>> tried;
  for (std::size_t q = 0; q < quads.size(); ++q) {
    if (quality[q] >= below) continue;
    for (int c = 0; c < 4; ++c) {
      const int u = quads[q][c], w = quads[q][(c + 1) % 4];
      if (!tried.insert(std::minmax(u, w)).second) continue;
      for (int r : at[u]) {
        if (r == int(q)) continue;
        const auto h = quads_hexagon(quads[q], quads[r], u, w);
        if (!h) continue;
        // u and w each lose a quad: a node inside keeps three at least, one on the boundary one.
        if ((!fixed[u] && at[u].size() < 4) || (!fixed[w] && at[w].size() < 4)) continue;
        for (int k : {1, 2}) {
          const auto& v = *h;
          if (has_edge(v[k], v[k + 3])) continue;
          Swapped s{quads, nodes, {}};
          const auto [one, other] = split_hexagon(v, k);
          s.quads[q] = one, s.quads[r] = other;
          // Only the nodes of the hexagon and their neighbours move.
          std::vector<bool> held(nodes.size(), true);
          const auto after = edge_neighbours(nodes.size(), s.quads);
          for (int n : v)
            for (int m : after[n]) held[m] = fixed[m];
          for (int n : v) held[n] = fixed[n];
          smooth_planar_quads(s.nodes, s.quads, held, normal);
          s.quality = planar_quad_qualities(s.nodes, s.quads, normal);
          out.push_back(std::move(s));
        }
      }
    }
  }
  return out;
}

}  // namespace

std::optional<std::array<int, 6>> quads_hexagon(const std::array<int, 4>& q, const std::array<int, 4>& r, int u, int w) {
  auto at = [](const std::array<int, 4>& c, int node) { return int(std::find(c.begin(), c.end(), node) - c.begin()); };
  const int i = at(q, u), j = at(r, w);
  if (i == 4 || j == 4 || q[(i + 1) % 4] != w || r[(j + 1) % 4] != u) return std::nullopt;
  const std::array<int, 6> h{w, q[(i + 2) % 4], q[(i + 3) % 4], u, r[(j + 2) % 4], r[(j + 3) % 4]};
  if (std::set<int>(h.begin(), h.end()).size() != 6) return std::nullopt;
  return h;
}

std::array<std::array<int, 4>, 2> split_hexagon(const std::array<int, 6>& h, int k) {
  return {{{h[k], h[(k + 1) % 6], h[(k + 2) % 6], h[(k + 3) % 6]}, {h[(k + 3) % 6], h[(k + 4) % 6], h[(k + 5) % 6], h[k]}}};
}

int swap_edges_round_worst_quads(std::vector<MeshPoint>& nodes, Quads& quads, const std::vector<bool>& fixed,
                                 const MeshPoint& normal, double below, double pairs_below) {
  int swapped = 0;
  Swapped mesh{quads, nodes, planar_quad_qualities(nodes, quads, normal)};
  auto done = [&] {
    quads = std::move(mesh.quads), nodes = std::move(mesh.nodes);
    return swapped;
  };
  while (swapped < kMostSwaps) {
    const auto& quality = mesh.quality;
    if (quality.empty()) return done();
    const double worst = *std::min_element(quality.begin(), quality.end());
    if (worst >= below) return done();
    auto first = swaps_round_worst_quads(mesh, fixed, normal, below);
    Swapped* chosen = nullptr;
    for (auto& s : first)
      if (lifts(chosen ? chosen->quality : quality, s.quality, below)) chosen = &s;
    if (chosen) {
      mesh = std::move(*chosen), ++swapped;
      continue;
    }
    // No one swap lifts them: two may, the first making way for the second (a triangle 0.66 across
    // between two cuts, 0.487 -> 0.60: bench/random_cuts, slanted, 7 cuts, seed 5 trial 10).
    // (Only round the quads under `pairs_below`: the pairs number the square of the swaps.)
    if (worst >= pairs_below) return done();
    std::optional<Swapped> pair;
    for (const auto& s : swaps_round_worst_quads(mesh, fixed, normal, pairs_below))
      for (auto& t : swaps_round_worst_quads(s, fixed, normal, pairs_below))
        if (lifts(pair ? pair->quality : quality, t.quality, below)) pair = std::move(t);
    if (!pair) return done();
    mesh = std::move(*pair), swapped += 2;
  }
  return done();
}

}  // namespace hexpen::core
