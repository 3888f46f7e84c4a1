#include "core/quad_corners.hpp"

#include <algorithm>
#include <cmath>

#include "core/quad_smoothing.hpp"
#include "core/quad_swaps.hpp"

namespace hexpen::core {

namespace {

constexpr double kOneQuadUnder = 120 * M_PI / 180;  // a boundary corner this sharp wants one quad

double angle_at(const MeshPoint& v, const MeshPoint& a, const MeshPoint& b) {
  const double u[3] = {a[0] - v[0], a[1] - v[1], a[2] - v[2]}, w[3] = {b[0] - v[0], b[1] - v[1], b[2] - v[2]};
  const double dot = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
  const double lengths = std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  return lengths > 0 ? std::acos(std::clamp(dot / lengths, -1.0, 1.0)) : 0;
}

}  // namespace

int undivide_corners(const std::vector<MeshPoint>& nodes, std::vector<std::array<int, 4>>& quads, const std::vector<bool>& boundary,
                     const std::vector<bool>& among) {
  auto at = quads_at(nodes.size(), quads);  // kept up to date as quads turn
  auto has = [&](int q, int node) { return std::find(quads[q].begin(), quads[q].end(), node) != quads[q].end(); };
  // Whether some quad has the edge from i to j (i and j adjacent in it).
  auto edge = [&](int i, int j) {
    for (int q : at[i])
      for (int c = 0; c < 4; ++c)
        if (quads[q][c] == i && (quads[q][(c + 1) % 4] == j || quads[q][(c + 3) % 4] == j)) return true;
    return false;
  };
  std::vector<bool> touched(quads.size(), false);
  int turned = 0;
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    if (!boundary[v] || at[v].size() != 2) continue;
    int q1 = at[v][0], q2 = at[v][1];
    if (touched[q1] || touched[q2] || !(among[q1] || among[q2])) continue;
    // Each quad from v: its next corner, the opposite one and the one before.
    auto from_v = [&](int q) {
      const auto& c = quads[q];
      const int i = int(std::find(c.begin(), c.end(), int(v)) - c.begin());
      return std::array<int, 3>{c[(i + 1) % 4], c[(i + 2) % 4], c[(i + 3) % 4]};
    };
    if (from_v(q1)[2] != from_v(q2)[0]) std::swap(q1, q2);  // q1 first round v, then q2
    const auto first = from_v(q1), second = from_v(q2);
    if (first[2] != second[0]) continue;  // they share no edge at v
    // The hexagon v, a, b, x, c, d round the two, x inside the face.
    const int a = first[0], b = first[1], x = first[2], c = second[1], d = second[2];
    // (x in four quads at least, so that it keeps three: in two, both sharing two of its edges,
    // its quads would fold onto each other. And v's two other edges each in one of the two: on
    // the boundary.)
    if (boundary[x] || at[x].size() < 4 || has(q2, a) || has(q1, d)) continue;
    if (angle_at(nodes[v], nodes[a], nodes[x]) + angle_at(nodes[v], nodes[x], nodes[d]) >= kOneQuadUnder) continue;
    const std::array<int, 6> hexagon{int(v), a, b, x, c, d};
    const auto across_ac = split_hexagon(hexagon, 1), across_bd = split_hexagon(hexagon, 2);
    // The corner's quad is (c, d, v, a) or (d, v, a, b): the one whose far corner lies nearer
    // where a parallelogram on the corner's two sides would have it. The other quad, (a, b, x, c)
    // or (b, x, c, d), may turn the wrong way until x is moved: the smoothing after places it.
    const MeshPoint far{nodes[a][0] + nodes[d][0] - nodes[v][0], nodes[a][1] + nodes[d][1] - nodes[v][1], nodes[a][2] + nodes[d][2] - nodes[v][2]};
    auto distance = [&](int k) { return std::hypot(nodes[k][0] - far[0], nodes[k][1] - far[1], nodes[k][2] - far[2]); };
    const bool ac_free = !edge(a, c), bd_free = !edge(b, d);
    if (!ac_free && !bd_free) continue;
    const auto& pair = ac_free && (!bd_free || distance(c) <= distance(b)) ? across_ac : across_bd;
    for (int k : {int(v), a, b, x, c, d}) std::erase_if(at[k], [&](int q) { return q == q1 || q == q2; });
    quads[q1] = pair[0], quads[q2] = pair[1];
    for (int q : {q1, q2})
      for (int k : quads[q]) at[k].push_back(q);
    touched[q1] = touched[q2] = true;
    ++turned;
  }
  return turned;
}

}  // namespace hexpen::core
