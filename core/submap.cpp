#include "core/submap.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "core/face_normal.hpp"
#include "core/quad_smoothing.hpp"

namespace hexpen::core {
namespace {

using Cell = std::pair<int, int>;  // grid coordinates (i, j)

// The edge's direction of travel (as the wire runs it) at its start or its end.
gp_Vec travel_tangent(const TopoDS_Edge& e, bool at_start) {
  BRepAdaptor_Curve c(e);
  const bool forward = e.Orientation() != TopAbs_REVERSED;
  gp_Pnt p;
  gp_Vec t;
  c.D1(at_start == forward ? c.FirstParameter() : c.LastParameter(), p, t);
  return forward ? t : -t;
}

// Is the cell centre (i + 1/2, j + 1/2) inside the grid polygon (crossings of a ray along +i)?
bool inside(const std::vector<Cell>& polygon, int i, int j) {
  const double x = i + 0.5, y = j + 0.5;
  bool in = false;
  for (std::size_t k = 0, l = polygon.size() - 1; k < polygon.size(); l = k++) {
    const auto [xk, yk] = polygon[k];
    const auto [xl, yl] = polygon[l];
    if ((yk > y) != (yl > y) && x < xl + (y - yl) * (xk - xl) / double(yk - yl)) in = !in;
  }
  return in;
}

}  // namespace

std::optional<SubmapSides> submap_sides(const TopoDS_Face& face) {
  TopTools_IndexedMapOfShape wires;
  TopExp::MapShapes(face, TopAbs_WIRE, wires);
  const auto outward = planar_outward_normal(face);
  if (wires.Extent() != 1 || !outward) return std::nullopt;
  const gp_Dir normal = *outward;
  std::vector<TopoDS_Edge> edges;
  std::vector<TopoDS_Vertex> starts;
  for (BRepTools_WireExplorer w(TopoDS::Wire(wires(1)), face); w.More(); w.Next()) {
    if (BRep_Tool::Degenerated(w.Current())) continue;
    edges.push_back(w.Current());
    starts.push_back(w.CurrentVertex());
  }
  const int m = int(edges.size());
  if (m < 4) return std::nullopt;
  // Quarter turns at the end of each edge: +1 an end, 0 a side, -1 a corner.
  std::vector<int> turn(m);
  int total = 0;
  for (int k = 0; k < m; ++k) {
    const gp_Vec a = travel_tangent(edges[k], false), b = travel_tangent(edges[(k + 1) % m], true);
    if (a.Magnitude() < 1e-12 || b.Magnitude() < 1e-12) return std::nullopt;
    const double angle = std::atan2(a.Crossed(b).Dot(gp_Vec(normal)), a.Dot(b));
    const int quarters = int(std::lround(angle / (std::numbers::pi / 2)));
    if (std::abs(quarters) > 1 || std::abs(angle - quarters * std::numbers::pi / 2) > std::numbers::pi / 6) return std::nullopt;
    turn[k] = quarters, total += quarters;
  }
  if (total == -4)  // the wire runs the other way round the normal
    for (auto& t : turn) t = -t;
  else if (total != 4)
    return std::nullopt;
  SubmapSides sides{edges, starts, {}};
  for (int k = 0, dir = 0; k < m; ++k) {
    sides.direction.push_back(dir);
    dir = (dir + turn[k] + 4) % 4;
  }
  return sides;
}

std::optional<QuadMesh> submap_face_mesh(const TopoDS_Face& face, const Intervals& intervals) {
  const auto sides = submap_sides(face);
  if (!sides) return std::nullopt;
  const auto& edges = sides->edges;
  const auto& starts = sides->starts;
  const int m = int(edges.size());
  // Walk the boundary on the grid: each edge's intervals are its steps in its direction.
  constexpr int kStep[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  QuadMesh mesh;
  std::map<Cell, int> node_at;
  std::vector<Cell> polygon;  // every boundary grid point, in order
  int i = 0, j = 0;
  auto add_node = [&](const gp_Pnt& p) {
    mesh.nodes.push_back({p.X(), p.Y(), p.Z()});
    return int(mesh.nodes.size()) - 1;
  };
  for (int k = 0; k < m; ++k) {
    const int n = intervals.of(edges[k]), dir = sides->direction[k];
    const auto points = edge_nodes(edges[k], intervals, starts[k]);
    if (points.empty()) return std::nullopt;
    if (k == 0) node_at[{0, 0}] = add_node(points[0]), polygon.push_back({0, 0});
    int previous = node_at.at({i, j});
    for (int s = 1; s <= n; ++s) {
      i += kStep[dir][0], j += kStep[dir][1];
      int id;
      if (k == m - 1 && s == n) {
        if (i != 0 || j != 0) return std::nullopt;  // the directions' intervals do not balance
        id = node_at.at({0, 0});
      } else {
        if (node_at.count({i, j})) return std::nullopt;  // the outline meets itself on the grid
        id = node_at[{i, j}] = add_node(points[s]);
        polygon.push_back({i, j});
      }
      mesh.boundary.push_back({previous, id, edges[k]});
      previous = id;
    }
  }
  const std::set<Cell> on_boundary(polygon.begin(), polygon.end());
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  for (const auto& [pi, pj] : polygon) i0 = std::min(i0, pi), i1 = std::max(i1, pi), j0 = std::min(j0, pj), j1 = std::max(j1, pj);

  // An interior grid point: between its interpolations along its row and its column, each
  // between the boundary points met first either way, weighted by the inverse square of their
  // span: the shorter holds more (across a strip, a row's points evenly spaced along its length
  // would shear the cells from the nodes its long sides have).
  auto interior = [&](int pi, int pj) -> std::optional<MeshPoint> {
    auto meet = [&](int di, int dj) -> std::optional<std::pair<int, int>> {  // (boundary node, steps)
      for (int s = 1, a = pi + di, b = pj + dj; a >= i0 && a <= i1 && b >= j0 && b <= j1; ++s, a += di, b += dj)
        if (on_boundary.count({a, b})) return std::pair{node_at.at({a, b}), s};
      return std::nullopt;
    };
    const auto left = meet(-1, 0), right = meet(1, 0), down = meet(0, -1), up = meet(0, 1);
    if (!left || !right || !down || !up) return std::nullopt;
    MeshPoint p{0, 0, 0};
    const double row = left->second + right->second, column = down->second + up->second;
    const double along_row = column * column / (row * row + column * column);
    auto blend = [&](const std::pair<int, int>& a, const std::pair<int, int>& b, double weight) {
      const double t = double(a.second) / (a.second + b.second);
      for (int c = 0; c < 3; ++c) p[c] += weight * ((1 - t) * mesh.nodes[a.first][c] + t * mesh.nodes[b.first][c]);
    };
    blend(*left, *right, along_row);
    blend(*down, *up, 1 - along_row);
    return p;
  };
  for (int a = i0; a < i1; ++a)
    for (int b = j0; b < j1; ++b) {
      if (!inside(polygon, a, b)) continue;
      std::array<int, 4> quad;
      const Cell corners[4] = {{a, b}, {a + 1, b}, {a + 1, b + 1}, {a, b + 1}};
      for (int c = 0; c < 4; ++c) {
        auto it = node_at.find(corners[c]);
        if (it == node_at.end()) {
          const auto p = interior(corners[c].first, corners[c].second);
          if (!p) return std::nullopt;
          mesh.nodes.push_back(*p);
          it = node_at.emplace(corners[c], int(mesh.nodes.size()) - 1).first;
        }
        quad[c] = it->second;
      }
      mesh.quads.push_back(quad);
    }
  if (mesh.quads.empty()) return std::nullopt;
  // A face far from its grid (curved sides bent past square) is left to the free mesher.
  const gp_Dir normal = *planar_outward_normal(face);
  const MeshPoint n{normal.X(), normal.Y(), normal.Z()};
  orient_planar_quads(mesh.nodes, mesh.quads, n);
  if (planar_quad_quality(mesh.nodes, mesh.quads, n).min < 0.2) return std::nullopt;
  return mesh;
}

}  // namespace hexpen::core
