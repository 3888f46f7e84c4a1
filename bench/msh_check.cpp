// msh_check FILE.msh: an independent reading of a hex mesh hexpen wrote. Gmsh reads the file
// and evaluates the elements' Jacobians with its own shape functions; nothing of hexpen's is
// linked. Prints one JSON object:
//   {"hexes", "nodes", "other_elements", "coincident_nodes", "faces_used_more_than_twice",
//    "boundary_faces", "boundary_edges_not_on_two", "sj_min", "sj_mean", "inverted",
//    "edge_ratio_min", "thin_hexes"}
// where a hex's scaled Jacobian is the least, over its eight corners and its centre, of the
// Jacobian's determinant over the product of its columns' lengths (Verdict's definition, which
// hexpen's `--json` reports), and "inverted" counts hexes at or below zero. "edge_ratio_min" is
// the least, over the hexes, of a hex's shortest edge over its longest, and "thin_hexes" counts
// those under a hundredth: the scaled Jacobian does not see an edge's length, so a row of
// hexes squeezed into a ribbon rates as well as cubes.
// Exit status 0 when the file was read, 1 when not.
#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: msh_check FILE.msh\n");
    return 1;
  }
  if (!std::filesystem::is_regular_file(argv[1])) {
    std::fprintf(stderr, "msh_check: %s: no such file\n", argv[1]);
    return 1;
  }
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  std::string why;
  try {
    gmsh::open(argv[1]);
  } catch (...) {
  }
  gmsh::logger::getLastError(why);
  if (!why.empty()) {
    std::fprintf(stderr, "msh_check: %s: Gmsh cannot read it: %s\n", argv[1], why.c_str());
    return 1;
  }
  std::vector<std::size_t> tags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(tags, coords, params);
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;
  gmsh::model::mesh::getElements(types, element_tags, element_nodes, 3);
  std::size_t other = 0;
  for (std::size_t t = 0; t < types.size(); ++t)
    if (types[t] != 5) other += element_tags[t].size();  // 5: the eight-node hexahedron
  std::vector<std::size_t> hexes, nodes;
  gmsh::model::mesh::getElementsByType(5, hexes, nodes);

  // Coincident nodes: any two within 1e-9 of the box's diagonal, found after sorting by x.
  std::vector<std::array<double, 3>> points;
  for (std::size_t i = 0; i < tags.size(); ++i) points.push_back({coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]});
  std::sort(points.begin(), points.end());
  double diagonal = 0;
  if (!points.empty())
    for (int c = 0; c < 3; ++c) {
      double lo = points[0][c], hi = points[0][c];
      for (const auto& p : points) lo = std::min(lo, p[c]), hi = std::max(hi, p[c]);
      diagonal += (hi - lo) * (hi - lo);
    }
  const double eps = 1e-9 * std::sqrt(diagonal);
  std::size_t coincident = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size() && points[j][0] - points[i][0] <= eps; ++j)
      if (std::hypot(points[j][0] - points[i][0], points[j][1] - points[i][1], points[j][2] - points[i][2]) <= eps)
        ++coincident;

  // Quad faces by their sorted node tags: once on the boundary, twice inside, never more.
  constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::map<std::array<std::size_t, 4>, int> uses;
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (const auto& f : kFaces) {
      std::array<std::size_t, 4> key;
      for (int k = 0; k < 4; ++k) key[k] = nodes[8 * h + f[k]];
      std::sort(key.begin(), key.end());
      ++uses[key];
    }
  std::size_t over = 0, boundary = 0;
  for (const auto& [key, n] : uses) over += n > 2, boundary += n == 1;
  // The boundary faces close up: each of their edges is on exactly two of them. A face on a
  // surface meshed differently from its two sides is a boundary face inside the solid, and
  // its rim's edges are on three or four.
  std::map<std::pair<std::size_t, std::size_t>, int> rim;
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (const auto& f : kFaces) {
      std::array<std::size_t, 4> key;
      for (int k = 0; k < 4; ++k) key[k] = nodes[8 * h + f[k]];
      std::array<std::size_t, 4> sorted = key;
      std::sort(sorted.begin(), sorted.end());
      if (uses[sorted] != 1) continue;
      for (int k = 0; k < 4; ++k) ++rim[std::minmax(key[k], key[(k + 1) % 4])];
    }
  std::size_t open_edges = 0;
  for (const auto& [edge, n] : rim) open_edges += n != 2;

  // Jacobians at the eight corners and the centre of Gmsh's reference hexahedron.
  const std::vector<double> at{-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1, 0, 0, 0};
  std::vector<double> jacobians, determinants, xyz;
  gmsh::model::mesh::getJacobians(5, at, jacobians, determinants, xyz);
  double worst = 1, sum = 0;
  std::size_t inverted = 0;
  for (std::size_t h = 0; h < hexes.size(); ++h) {
    double q = 1;
    for (std::size_t k = 9 * h; k < 9 * h + 9; ++k) {
      const double* j = &jacobians[9 * k];
      const double lengths = std::hypot(j[0], j[1], j[2]) * std::hypot(j[3], j[4], j[5]) * std::hypot(j[6], j[7], j[8]);
      q = std::min(q, lengths > 0 ? determinants[k] / lengths : -1.0);
    }
    worst = std::min(worst, q), sum += q, inverted += q <= 0;
  }
  // Each hex's shortest edge over its longest.
  std::map<std::size_t, std::size_t> index;  // node tag -> its place in `coords`
  for (std::size_t i = 0; i < tags.size(); ++i) index[tags[i]] = i;
  constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  double least_ratio = 1;
  std::size_t thin = 0;
  for (std::size_t h = 0; h < hexes.size(); ++h) {
    double shortest = 1e300, longest = 0;
    for (const auto& e : kEdges) {
      const double* a = &coords[3 * index[nodes[8 * h + e[0]]]];
      const double* b = &coords[3 * index[nodes[8 * h + e[1]]]];
      const double l = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      shortest = std::min(shortest, l), longest = std::max(longest, l);
    }
    const double ratio = longest > 0 ? shortest / longest : 0;
    least_ratio = std::min(least_ratio, ratio), thin += ratio < 0.01;
  }
  std::printf(
      "{\"hexes\": %zu, \"nodes\": %zu, \"other_elements\": %zu, \"coincident_nodes\": %zu, "
      "\"faces_used_more_than_twice\": %zu, \"boundary_faces\": %zu, \"boundary_edges_not_on_two\": %zu, "
      "\"sj_min\": %.6f, \"sj_mean\": %.6f, \"inverted\": %zu, \"edge_ratio_min\": %.6f, \"thin_hexes\": %zu}\n",
      hexes.size(), tags.size(), other, coincident, over, boundary, open_edges, hexes.empty() ? 0.0 : worst,
      hexes.empty() ? 0.0 : sum / double(hexes.size()), inverted, hexes.empty() ? 0.0 : least_ratio, thin);
  gmsh::finalize();
  return 0;
}
