#include "core/tri_primitive.hpp"

#include <BRepTools_WireExplorer.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Vec.hxx>

#include <array>
#include <cmath>
#include <vector>

#include "core/face_normal.hpp"
#include "core/quad_smoothing.hpp"
#include "core/transfinite.hpp"

namespace hexpen::core {
namespace {

// The nodes `from` to `to` (indices into `nodes`) and `count` - 1 new ones evenly between.
std::vector<int> straight_line(int from, int to, int count, std::vector<MeshPoint>& nodes) {
  std::vector<int> line{from};
  const MeshPoint a = nodes[from], b = nodes[to];
  for (int k = 1; k < count; ++k) {
    const double t = double(k) / count;
    nodes.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
    line.push_back(int(nodes.size()) - 1);
  }
  line.push_back(to);
  return line;
}

// A patch mapped by transfinite interpolation from its four sides (node indices): `bottom` from
// corner 00 to 10, `right` 10 to 11, `top` 01 to 11, `left` 00 to 01; opposite sides as long.
void map_patch(const std::vector<int>& bottom, const std::vector<int>& right, const std::vector<int>& top,
               const std::vector<int>& left, QuadMesh& m) {
  const int ni = int(bottom.size()) - 1, nj = int(left.size()) - 1;
  std::vector<int> grid((ni + 1) * (nj + 1));
  auto at = [&](int i, int j) -> int& { return grid[j * (ni + 1) + i]; };
  auto p = [&](int n) { return gp_XYZ(m.nodes[n][0], m.nodes[n][1], m.nodes[n][2]); };
  for (int j = 0; j <= nj; ++j)
    for (int i = 0; i <= ni; ++i) {
      if (j == 0) at(i, j) = bottom[i];
      else if (j == nj) at(i, j) = top[i];
      else if (i == 0) at(i, j) = left[j];
      else if (i == ni) at(i, j) = right[j];
      else {
        const double u = double(i) / ni, v = double(j) / nj;
        const gp_XYZ q = transfinite(u, v, p(bottom[i]), p(top[i]), p(left[j]), p(right[j]), p(bottom[0]), p(bottom[ni]), p(top[0]), p(top[ni]));
        m.nodes.push_back({q.X(), q.Y(), q.Z()});
        at(i, j) = int(m.nodes.size()) - 1;
      }
    }
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) m.quads.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
}

std::vector<int> reversed(std::vector<int> v) { return {v.rbegin(), v.rend()}; }

}  // namespace

std::optional<QuadMesh> tri_primitive_face_mesh(const TopoDS_Face& face, const Intervals& intervals) {
  const auto normal = planar_outward_normal(face);
  const auto outline = normal ? face_outline(face, intervals) : std::nullopt;
  if (!outline) return std::nullopt;
  // The outline's nodes in order round it, each segment with its edge.
  QuadMesh m;
  for (const auto& p : outline->points) m.nodes.push_back({p.X(), p.Y(), p.Z()});
  const auto& segment_edge = outline->segment_edge;
  const int n = int(m.nodes.size());
  if (n < 6) return std::nullopt;
  const auto corners = outline_corners(*outline);
  if (corners.size() != 3) return std::nullopt;
  const auto side = outline_sides(*outline, corners);  // node indices along each side, corner to corner
  for (int i = 0; i < n; ++i) m.boundary.push_back({i, (i + 1) % n, segment_edge[i]});
  // Corners A, B, C at the starts of sides 0 (A to B), 1 (B to C) and 2 (C to A); P, Q, R the
  // nodes the centre O is joined to on each. A's patch A-P-O-R has x intervals along AB and y
  // along CA; mapped patches then need BQ = y, QC = x, CR = n0 - x.
  const int n0 = int(side[0].size()) - 1, n1 = int(side[1].size()) - 1, n2 = int(side[2].size()) - 1;
  if ((n0 + n1 + n2) % 2 != 0) return std::nullopt;
  const int x = (n0 + n1 - n2) / 2, y = (n1 + n2 - n0) / 2;
  if (x < 1 || y < 1 || n0 - x < 1) return std::nullopt;
  const int P = side[0][x], Q = side[1][y], R = side[2][n0 - x];
  MeshPoint centre{};
  for (int c = 0; c < 3; ++c) centre[c] = (m.nodes[P][c] + m.nodes[Q][c] + m.nodes[R][c]) / 3;
  m.nodes.push_back(centre);
  const int O = int(m.nodes.size()) - 1;
  const auto PO = straight_line(P, O, y, m.nodes), QO = straight_line(Q, O, n0 - x, m.nodes), RO = straight_line(R, O, x, m.nodes);
  auto part = [](const std::vector<int>& s, int from, int to) { return std::vector<int>(s.begin() + from, s.begin() + to + 1); };
  map_patch(part(side[0], 0, x), PO, RO, reversed(part(side[2], n0 - x, n2)), m);   // A
  map_patch(part(side[1], 0, y), QO, PO, reversed(part(side[0], x, n0)), m);        // B
  map_patch(part(side[2], 0, n0 - x), RO, QO, reversed(part(side[1], y, n1)), m);   // C
  const MeshPoint along{normal->X(), normal->Y(), normal->Z()};
  orient_planar_quads(m.nodes, m.quads, along);
  const auto fixed = boundary_nodes(m);
  smooth_planar_quads(m.nodes, m.quads, fixed, along);
  return m;
}

}  // namespace hexpen::core
