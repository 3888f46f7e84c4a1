#include "core/disk_mesh.hpp"

#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <cmath>

#include "core/quad_smoothing.hpp"
#include "core/transfinite.hpp"

namespace hexpen::core {
namespace {

constexpr double kBlockScale =
    0.4;  // the block's corners 0.4 of the way out (0.5: fewer rows, a coarse disk 0.954 -> 0.941)

// The disk with the block's first corner at outline node `start`, `a` + `b` = half the
// outline's nodes.
QuadMesh disk_layout(const WireNodes& wire, int start, int a, int b, double size) {
  const std::vector<gp_Pnt>& outline = wire.points;
  const int n = int(outline.size());
  gp_XYZ sum(0, 0, 0);
  for (const auto& p : outline) sum += p.XYZ();
  const gp_XYZ centre = sum / n;
  auto outline_at = [&](int i) { return outline[(start + i) % n].XYZ(); };
  // The block's rim, node i facing outline node start + i: its corners at kBlockScale of the way
  // out, its sides halfway between straight and the outline's shape scaled down.
  const int corner[5] = {0, a, a + b, 2 * a + b, n};
  std::vector<gp_XYZ> rim(n);
  for (int side = 0; side < 4; ++side) {
    const gp_XYZ p = centre + kBlockScale * (outline_at(corner[side]) - centre);
    const gp_XYZ q = centre + kBlockScale * (outline_at(corner[side + 1] % n) - centre);
    const int length = corner[side + 1] - corner[side];
    for (int k = 0; k < length; ++k) {
      const double t = double(k) / length;
      const gp_XYZ straight = (1 - t) * p + t * q;
      const gp_XYZ scaled = centre + kBlockScale * (outline_at(corner[side] + k) - centre);
      rim[corner[side] + k] = 0.5 * (straight + scaled);
    }
  }
  double gap = 0;
  for (int i = 0; i < n; ++i) gap += (outline_at(i) - rim[i]).Modulus() / n;
  const int layers = std::max(1, int(std::lround(gap / size)));

  QuadMesh m;
  auto ring_node = [&](int i, int r) { return r * n + (i % n); };
  for (int r = 0; r <= layers; ++r)
    for (int i = 0; i < n; ++i) {
      const double t = double(r) / layers;
      const gp_XYZ p = (1 - t) * rim[i] + t * outline_at(i);
      m.nodes.push_back({p.X(), p.Y(), p.Z()});
    }
  // The block: logical (u, v) in [0, a] x [0, b]; its rim runs u along v = 0, then v along u = a,
  // back along v = b and down u = 0, the rim's order. Inner nodes by transfinite interpolation.
  auto rim_index = [&](int u, int v) {
    if (v == 0) return u;
    if (u == a) return a + v;
    if (v == b) return a + b + (a - u);
    return (n - v) % n;  // u == 0
  };
  std::vector<int> inner((a + 1) * (b + 1), -1);
  auto block_node = [&](int u, int v) {
    if (u == 0 || v == 0 || u == a || v == b) return ring_node(rim_index(u, v), 0);
    return inner[v * (a + 1) + u];
  };
  for (int v = 1; v < b; ++v)
    for (int u = 1; u < a; ++u) {
      const double s = double(u) / a, t = double(v) / b;
      auto at = [&](int uu, int vv) { return rim[rim_index(uu, vv)]; };
      const gp_XYZ p = transfinite(s, t, at(u, 0), at(u, b), at(0, v), at(a, v), at(0, 0), at(a, 0), at(0, b), at(a, b));
      inner[v * (a + 1) + u] = int(m.nodes.size());
      m.nodes.push_back({p.X(), p.Y(), p.Z()});
    }
  for (int v = 0; v < b; ++v)
    for (int u = 0; u < a; ++u)
      m.quads.push_back(
          {block_node(u, v), block_node(u + 1, v), block_node(u + 1, v + 1), block_node(u, v + 1)});
  // The rows turn the same way as the block: along the rim, then outwards.
  for (int r = 0; r < layers; ++r)
    for (int i = 0; i < n; ++i)
      m.quads.push_back(
          {ring_node(i, r), ring_node(i, r + 1), ring_node(i + 1, r + 1), ring_node(i + 1, r)});
  for (int i = 0; i < n; ++i)
    m.boundary.push_back(
        {ring_node(i, layers), ring_node(i + 1, layers), wire.edges[(start + i) % n]});
  return m;
}

}  // namespace

std::optional<QuadMesh> disk_face_mesh(const TopoDS_Face& face, const Intervals& intervals) {
  const double size = intervals.size();
  TopTools_IndexedMapOfShape wires;
  TopExp::MapShapes(face, TopAbs_WIRE, wires);
  if (wires.Extent() != 1) return std::nullopt;
  const auto wire = wire_nodes(TopoDS::Wire(wires(1)), face, intervals);
  if (!wire) return std::nullopt;
  return disk_face_mesh(face, size, *wire);
}

std::optional<QuadMesh> disk_face_mesh(const TopoDS_Face& face, double size, const WireNodes& wire) {
  TopTools_IndexedMapOfShape wires;
  TopExp::MapShapes(face, TopAbs_WIRE, wires);
  if (wires.Extent() != 1) return std::nullopt;
  const std::vector<gp_Pnt>& outline = wire.points;
  const int n = int(outline.size());
  if (n < 8 || n % 2 != 0) return std::nullopt;
  gp_XYZ newell(0, 0, 0);
  for (int i = 0; i < n; ++i) newell += outline[i].XYZ().Crossed(outline[(i + 1) % n].XYZ());
  if (newell.Modulus() < 1e-12) return std::nullopt;
  const gp_XYZ unit = newell.Normalized();
  const MeshPoint normal{unit.X(), unit.Y(), unit.Z()};
  // The block as square as the count allows; its first corner tried at a few places round a
  // half turn (an oval wants the block's long side along its own) and the best layout smoothed.
  // A layout with a quad turned over (rows crossing, an outline the centre cannot see all round)
  // is refused: smoothing keeps the turning of the quads' majority and would not undo it.
  const int a = n / 4, b = n / 2 - a;
  std::optional<QuadMesh> best;
  QuadQuality best_quality{0, 0};
  const int step = std::max(1, n / 16);
  for (int start = 0; start < n / 2; start += step) {
    QuadMesh m = disk_layout(wire, start, a, b, size);
    const auto q = planar_quad_quality(m.nodes, m.quads, normal);
    if (q.min > 0 && (!best || q.min > best_quality.min ||
                      (q.min == best_quality.min && q.mean > best_quality.mean)))
      best = std::move(m), best_quality = q;
  }
  if (!best) return std::nullopt;
  const auto fixed = boundary_nodes(*best);
  smooth_planar_quads(best->nodes, best->quads, fixed, normal);
  return best;
}

}  // namespace hexpen::core
