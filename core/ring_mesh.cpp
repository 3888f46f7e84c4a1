#include "core/ring_mesh.hpp"

#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <Geom_Curve.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <cmath>
#include <set>

namespace hexpen::core {
namespace {

// The hole as seen from its centre: points along it, by their angle round the centre in the
// face's plane.
struct HoleView {
  gp_Pnt centre;
  gp_Dir normal;
  gp_Vec u, v;  // the plane's axes
  struct Sample {
    double angle;
    gp_Pnt point;
  };
  std::vector<Sample> samples;  // by angle

  double angle_of(const gp_Pnt& p) const {
    const gp_Vec d(centre, p);
    return std::atan2(d.Dot(v), d.Dot(u));
  }
  // Where the ray from the centre at `angle` crosses the chord between the two samples whose
  // angles bracket it.
  gp_Pnt on_ray(double angle) const {
    const std::size_t n = samples.size();
    std::size_t k = 0;
    for (; k < n; ++k) {
      const double a = samples[k].angle, b = samples[(k + 1) % n].angle + (k + 1 == n ? 2 * M_PI : 0);
      double x = angle;
      while (x < a) x += 2 * M_PI;
      if (x <= b) break;
    }
    const gp_Pnt& p = samples[k % n].point;
    const gp_Pnt& q = samples[(k + 1) % n].point;
    const gp_Vec a(centre, p), chord(p, q);
    const double rx = std::cos(angle), ry = std::sin(angle);
    const double ax = a.Dot(u), ay = a.Dot(v), cx = chord.Dot(u), cy = chord.Dot(v);
    const double across = rx * cy - ry * cx;
    const double t = std::abs(across) > 1e-300 ? std::clamp(-(rx * ay - ry * ax) / across, 0.0, 1.0) : 0;
    return gp_Pnt(p.XYZ() + t * chord.XYZ());
  }
};

// Seen from the centre of its points, the hole must turn one way all round (star-shaped), else
// rays from the centre would cross it twice; nothing then.
std::optional<HoleView> view_hole(const std::vector<TopoDS_Edge>& edges, const std::vector<gp_Pnt>& outline) {
  HoleView h;
  std::vector<gp_Pnt> along;
  for (const auto& e : edges) {
    const auto points = edge_points(e, 32, TopExp::FirstVertex(e, true));
    if (points.size() < 2) return std::nullopt;
    along.insert(along.end(), points.begin(), points.end() - 1);
  }
  gp_XYZ sum(0, 0, 0), newell(0, 0, 0);
  for (const auto& p : along) sum += p.XYZ();
  h.centre = gp_Pnt(sum / double(along.size()));
  for (std::size_t i = 0; i < outline.size(); ++i) newell += outline[i].XYZ().Crossed(outline[(i + 1) % outline.size()].XYZ());
  if (newell.Modulus() < 1e-12) return std::nullopt;
  h.normal = gp_Dir(newell);
  gp_Vec x(h.centre, outline[0]);
  x -= gp_Vec(h.normal) * x.Dot(gp_Vec(h.normal));
  if (x.Magnitude() < 1e-12) return std::nullopt;
  h.u = x.Normalized(), h.v = gp_Vec(h.normal).Crossed(h.u);
  double turned = 0;
  int forward = 0, backward = 0;
  for (std::size_t k = 0; k < along.size(); ++k) {
    const double step = std::remainder(h.angle_of(along[(k + 1) % along.size()]) - h.angle_of(along[k]), 2 * M_PI);
    turned += step;
    (step > 0 ? forward : backward) += 1;
  }
  if (std::abs(std::abs(turned) - 2 * M_PI) > 1e-3 || (forward > 0 && backward > 0)) return std::nullopt;
  for (const auto& p : along) h.samples.push_back({h.angle_of(p), p});
  std::sort(h.samples.begin(), h.samples.end(), [](const auto& a, const auto& b) { return a.angle < b.angle; });
  return h;
}

// The point of an edge nearest p: its feet from p and its ends (a foot is found only where the
// curve is square to p).
std::optional<gp_Pnt> nearest_on(const TopoDS_Edge& e, const gp_Pnt& p) {
  double first, last;
  const Handle(Geom_Curve) curve = BRep_Tool::Curve(e, first, last);
  if (curve.IsNull()) return std::nullopt;
  gp_Pnt best = curve->Value(first);
  if (curve->Value(last).SquareDistance(p) < best.SquareDistance(p)) best = curve->Value(last);
  GeomAPI_ProjectPointOnCurve feet(p, curve, first, last);
  for (int k = 1; k <= feet.NbPoints(); ++k)
    if (feet.Point(k).SquareDistance(p) < best.SquareDistance(p)) best = feet.Point(k);
  return best;
}

// The hole's edge nearest p, and its point nearest p.
std::optional<std::pair<int, gp_Pnt>> on_hole(const std::vector<TopoDS_Edge>& edges, const gp_Pnt& p) {
  std::optional<std::pair<int, gp_Pnt>> best;
  for (int e = 0; e < int(edges.size()); ++e) {
    const auto q = nearest_on(edges[e], p);
    if (!q) return std::nullopt;
    if (!best || q->SquareDistance(p) < best->second.SquareDistance(p)) best = {e, *q};
  }
  return best;
}

}  // namespace

std::optional<QuadMesh> ring_face_mesh(const TopoDS_Face& face, const Intervals& intervals, const WireNodes* given) {
  const double size = intervals.size();
  TopTools_IndexedMapOfShape wires;
  TopExp::MapShapes(face, TopAbs_WIRE, wires);
  if (wires.Extent() != 2) return std::nullopt;
  // The outline is the wire with the larger box (BRepTools::OuterWire goes by the
  // parametrisation, which some STEP faces have the other way).
  auto extent = [](const TopoDS_Shape& w) {
    Bnd_Box box;
    BRepBndLib::Add(w, box);
    return box.IsVoid() ? 0.0 : box.SquareExtent();
  };
  const bool first_outer = extent(wires(1)) >= extent(wires(2));
  const TopoDS_Wire outer = TopoDS::Wire(wires(first_outer ? 1 : 2)), hole = TopoDS::Wire(wires(first_outer ? 2 : 1));
  std::vector<TopoDS_Edge> hole_edges;
  for (BRepTools_WireExplorer w(hole, face); w.More(); w.Next()) hole_edges.push_back(w.Current());
  if (hole_edges.empty()) return std::nullopt;

  // The outline's nodes, edge by edge, and the edge of each segment.
  const auto wire = given ? std::optional<WireNodes>(*given) : wire_nodes(outer, face, intervals);
  if (!wire) return std::nullopt;
  const std::vector<gp_Pnt>& outline = wire->points;
  const std::vector<TopoDS_Edge>& outline_edge = wire->edges;
  const int n = int(outline.size());
  if (n < 4) return std::nullopt;
  const auto view = view_hole(hole_edges, outline);
  if (!view) return std::nullopt;

  // Each hole node where the ray from the hole's centre to its outline node crosses the hole,
  // so that rows run radially; the hole's vertices (where its curves meet) take the nearest node.
  std::vector<gp_Pnt> inner(n);
  for (int i = 0; i < n; ++i) {
    const auto exact = on_hole(hole_edges, view->on_ray(view->angle_of(outline[i])));
    if (!exact) return std::nullopt;
    inner[i] = exact->second;
  }
  if (hole_edges.size() > 1) {
    TopTools_IndexedMapOfShape vertices;
    TopExp::MapShapes(hole, TopAbs_VERTEX, vertices);
    std::set<int> taken;
    for (int v = 1; v <= vertices.Extent(); ++v) {
      const gp_Pnt at = BRep_Tool::Pnt(TopoDS::Vertex(vertices(v)));
      int nearest = 0;
      for (int i = 1; i < n; ++i)
        if (inner[i].SquareDistance(at) < inner[nearest].SquareDistance(at)) nearest = i;
      if (!taken.insert(nearest).second) return std::nullopt;  // two vertices between the same rows
      inner[nearest] = at;
    }
  }
  // Each hole segment's edge: the one nearest the middle of its arc.
  std::vector<TopoDS_Edge> inner_edge(n);
  for (int i = 0; i < n; ++i) {
    const double a0 = view->angle_of(inner[i]);
    const auto middle = on_hole(hole_edges, view->on_ray(a0 + std::remainder(view->angle_of(inner[(i + 1) % n]) - a0, 2 * M_PI) / 2));
    if (!middle) return std::nullopt;
    inner_edge[i] = hole_edges[middle->first];
  }

  // Rows across the ring, as many nodes as the mean gap holds elements.
  double gap = 0;
  for (int i = 0; i < n; ++i) gap += outline[i].Distance(inner[i]) / n;
  const int layers = std::max(1, int(std::lround(gap / size)));
  QuadMesh m;
  auto at = [&](int i, int r) { return r * n + (i % n); };
  for (int r = 0; r <= layers; ++r)
    for (int i = 0; i < n; ++i) {
      const double t = double(r) / layers;
      const gp_XYZ p = (1 - t) * inner[i].XYZ() + t * outline[i].XYZ();
      m.nodes.push_back({p.X(), p.Y(), p.Z()});
    }
  for (int r = 0; r < layers; ++r)
    for (int i = 0; i < n; ++i) m.quads.push_back({at(i, r), at(i + 1, r), at(i + 1, r + 1), at(i, r + 1)});
  for (int i = 0; i < n; ++i) {
    m.boundary.push_back({at(i, layers), at(i + 1, layers), outline_edge[i]});
    m.boundary.push_back({at(i + 1, 0), at(i, 0), inner_edge[i]});
  }
  // A row that crosses another shows as a quad turned against the others, or one not convex.
  auto point = [&](int k) { return gp_Pnt(m.nodes[k][0], m.nodes[k][1], m.nodes[k][2]); };
  gp_Vec facing(0, 0, 0);
  for (const auto& q : m.quads) facing += gp_Vec(point(q[0]), point(q[2])).Crossed(gp_Vec(point(q[1]), point(q[3])));
  for (const auto& q : m.quads)
    for (int c = 0; c < 4; ++c) {
      const gp_Pnt o = point(q[c]);
      if (gp_Vec(o, point(q[(c + 1) % 4])).Crossed(gp_Vec(o, point(q[(c + 3) % 4]))).Dot(facing) <= 0) return std::nullopt;
    }
  return m;
}

}  // namespace hexpen::core
