#include "core/sweep_mesher.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <Precision.hxx>
#include <Standard_Failure.hxx>
#include <ShapeAnalysis_Curve.hxx>
#include <ElCLib.hxx>
#include <GeomAPI_ExtremaCurveCurve.hxx>
#include <GeomAPI_IntCS.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_Line.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <Geom_Plane.hxx>
#include <GeomProjLib.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <IntCurvesFace_Intersector.hxx>
#include <Geom_Surface.hxx>
#include <TopTools_ListOfShape.hxx>
#include <gp_Lin.hxx>
#include <gp_Pln.hxx>
#include <gp_Trsf.hxx>
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GCPnts_UniformAbscissa.hxx>
#include <GProp_GProps.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>

#include <algorithm>
#include <functional>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <memory>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "core/affine_fit.hpp"
#include "core/disk_mesh.hpp"
#include "core/distance_to_surface.hpp"
#include "core/edge_tolerance_band.hpp"
#include "core/face_normal.hpp"
#include "core/face_outline.hpp"
#include "core/hex_smoothing.hpp"
#include "core/level_pieces.hpp"
#include "core/model_impl.hpp"
#include "core/on_threads.hpp"
#include "core/quad_corners.hpp"
#include "core/quad_mesher.hpp"
#include "core/quad_smoothing.hpp"
#include "core/quad_swaps.hpp"
#include "core/ring_mesh.hpp"
#include "core/submap.hpp"
#include "core/transfinite.hpp"
#include "core/tri_primitive.hpp"

namespace hexpen::core {
namespace {

constexpr double kParallel = 1e-6;  // |normal . direction| below this: the face contains the direction
constexpr double kSmoothUnder = 0.6;  // hexes under this scaled Jacobian get their nodes smoothed (core/hex_smoothing.hpp)

std::string surface_name(const EntityIds& ids, const TopoDS_Shape& face) {
  return "surface " + std::to_string(ids.id(EntityKind::Surface, face));
}

// The least and greatest of outward normal . d on a 5 x 5 grid across the face's parameter range.
std::pair<double, double> normal_range(const TopoDS_Face& face, const gp_Dir& d) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  BRepAdaptor_Surface s(face, true);
  BRepLProp_SLProps props(s, 1, 1e-9);
  const double outward = face.Orientation() == TopAbs_REVERSED ? -1 : 1;
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) {
      props.SetParameters(u0 + (u1 - u0) * (0.05 + 0.9 * i / 4), v0 + (v1 - v0) * (0.05 + 0.9 * j / 4));
      if (!props.IsNormalDefined()) continue;
      const double along = outward * props.Normal().Dot(d);
      lo = std::min(lo, along), hi = std::max(hi, along);
    }
  return {lo, hi};
}

// Does the face contain the direction everywhere (a plane along it, a cylinder about it, an
// extrusion along it)?
bool face_contains_direction(const TopoDS_Face& face, const gp_Dir& d) {
  // Planes and cylinders, most of a part's faces, from their axis alone.
  BRepAdaptor_Surface kind(face, false);
  if (kind.GetType() == GeomAbs_Plane) return std::abs(kind.Plane().Axis().Direction().Dot(d)) <= kParallel;
  if (kind.GetType() == GeomAbs_Cylinder) return gp_Vec(kind.Cylinder().Axis().Direction()).Crossed(gp_Vec(d)).Magnitude() <= kParallel;
  const auto [lo, hi] = normal_range(face, d);
  return lo > hi || std::max(std::abs(lo), std::abs(hi)) <= kParallel;  // (no normal defined: none against it)
}

// Does the face look along `d` everywhere, so that a line along `d` from the far end meets it
// once: a domed or sculpted end to sweep onto? (At 0.05 the end meets the sweep at 87 degrees.)
bool faces_along(const TopoDS_Face& face, const gp_Dir& d) {
  const auto [lo, hi] = normal_range(face, d);
  return lo <= hi && lo >= 0.05;
}

// How far the face reaches along `d` (its box's furthest corner: exact when `d` is an axis).
double reach(const TopoDS_Face& face, const gp_Dir& d) {
  Bnd_Box box;
  BRepBndLib::AddOptimal(face, box, false, false);
  double x[2], y[2], z[2];
  box.Get(x[0], y[0], z[0], x[1], y[1], z[1]);
  double most = -1e300;
  for (double a : x)
    for (double b : y)
      for (double c : z) most = std::max(most, a * d.X() + b * d.Y() + c * d.Z());
  return most;
}

double face_area(const TopoDS_Face& f) {
  GProp_GProps g;
  BRepGProp::SurfaceProperties(f, g);
  return g.Mass();
}

// How far the faces' summed area may be off with no material lost: each edge may lie anywhere
// within its tolerance of the curve (a STEP rod's end circle, 5e-5: one end's area 2e-6 of it
// off the other's).
double outline_band(const std::vector<TopoDS_Face>& faces) {
  double band = 0;
  for (const auto& f : faces) band += edge_tolerance_band(f);
  return band;
}

// A translational sweep: source faces in one plane facing back along the direction, target
// faces in another facing along it, every other face containing the direction. Several source
// or target faces (an end imprinted by a neighbour) make a many-to-one sweep. A tapered sweep
// (a frustum, a drafted boss) has one source and one target face, parallel, and linking faces
// that each bridge them (one edge on either end, the others from end to end), not all
// containing the direction.
// A sweep onto a curved end (a domed or sculpted target): planar source faces in one plane, a
// target face that is not planar but looks along the direction everywhere, every other face
// containing the direction; each node goes straight along it onto the target. The end may be
// several such faces and planar ones facing along the sweep (the flat ring round a blind hole's
// drill point): the source is then split along their common curves carried onto it.
// A rotational sweep (a bend): one planar source face and one target face, both in planes
// through an axis, the target the source turned about it, every other face a surface of
// revolution about it (a torus, a coaxial cylinder, a plane across the axis).
struct SweepPlan {
  SweepVerdict verdict;
  std::vector<TopoDS_Face> sources, targets;
  gp_Dir direction;
  bool tapered = false;
  bool curved_target = false;
  std::optional<gp_Ax1> axis;  // a rotational sweep's, turning the source by `angle` onto the target
  double angle = 0;
};

// The axis of a face that is a surface of revolution (torus, cylinder, cone, revolved curve).
std::optional<gp_Ax1> revolution_axis(const TopoDS_Face& face) {
  BRepAdaptor_Surface s(face, false);
  switch (s.GetType()) {
    case GeomAbs_Torus: return s.Torus().Axis();
    case GeomAbs_Cylinder: return s.Cylinder().Axis();
    case GeomAbs_Cone: return s.Cone().Axis();
    case GeomAbs_SurfaceOfRevolution: return s.AxeOfRevolution();
    default: return std::nullopt;
  }
}

bool same_axis(const gp_Ax1& a, const gp_Ax1& b, double tolerance) {
  return a.Direction().IsParallel(b.Direction(), 1e-6) && gp_Lin(a).Distance(b.Location()) <= tolerance;
}

// Does the face stay on itself when turned about the axis? A plane across it, a surface of
// revolution about it, a sphere centred on it; any other surface (a revolved fillet stored as a
// B-spline: the shared pump cover's) where, on a 5 x 5 grid of its parameters, the turn's
// direction lies in its tangent plane (within a milliradian).
bool revolves_about(const TopoDS_Face& face, const gp_Ax1& axis, double tolerance) {
  if (const auto n = planar_outward_normal(face)) return n->IsParallel(axis.Direction(), 1e-6);
  if (const auto own = revolution_axis(face)) return same_axis(*own, axis, tolerance);
  BRepAdaptor_Surface s(face, false);
  if (s.GetType() == GeomAbs_Sphere) return gp_Lin(axis).Distance(s.Sphere().Location()) <= tolerance;
  if (s.GetType() == GeomAbs_Plane) return false;
  const double u0 = s.FirstUParameter(), u1 = s.LastUParameter(), v0 = s.FirstVParameter(), v1 = s.LastVParameter();
  if (!std::isfinite(u1 - u0) || !std::isfinite(v1 - v0)) return false;
  int tested = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      gp_Pnt p;
      gp_Vec du, dv;
      s.D1(u0 + (u1 - u0) * (i + 0.5) / 5, v0 + (v1 - v0) * (j + 0.5) / 5, p, du, dv);
      const gp_Vec normal = du.Crossed(dv), turning = gp_Vec(axis.Direction()).Crossed(gp_Vec(axis.Location(), p));
      if (normal.Magnitude() < 1e-12 || turning.Magnitude() <= tolerance) continue;  // singular, or on the axis
      if (std::abs(normal.Normalized().Dot(turning.Normalized())) > 1e-3) return false;
      ++tested;
    }
  return tested > 0;
}

// A rotational sweep from `source` about `axis`, or nothing: the target is the planar face the
// source turns onto about it.
std::optional<SweepPlan> rotational_plan(const TopoDS_Face& source, const std::optional<gp_Ax1>& axis,
                                         const TopTools_IndexedMapOfShape& faces, double tolerance) {
  const auto n = planar_outward_normal(source);
  if (!n || !axis) return std::nullopt;
  const gp_Dir d = n->Reversed();  // into the volume
  const gp_Pln plane = BRepAdaptor_Surface(source).Plane();
  if (std::abs(plane.Axis().Direction().Dot(axis->Direction())) > 1e-6 || plane.Distance(axis->Location()) > tolerance)
    return std::nullopt;  // the axis is not in the source's plane
  GProp_GProps props;
  BRepGProp::SurfaceProperties(source, props);
  const gp_Pnt centre = props.CentreOfMass();  // of a ring, in its hole
  const BRepAdaptor_Curve first_edge(TopoDS::Edge(TopExp_Explorer(source, TopAbs_EDGE).Current()));
  const gp_Pnt on_source = first_edge.Value((first_edge.FirstParameter() + first_edge.LastParameter()) / 2);
  // Turning about `a` must move the source's centre into the volume.
  gp_Dir a = axis->Direction();
  if (gp_Vec(a).Crossed(gp_Vec(axis->Location(), centre)).Dot(gp_Vec(d)) < 0) a.Reverse();
  const gp_Ax1 turn(axis->Location(), a);
  std::optional<SweepPlan> plan;
  for (int j = 1; j <= faces.Extent(); ++j) {
    const TopoDS_Face f = TopoDS::Face(faces(j));
    if (f.IsSame(source)) continue;
    if (revolves_about(f, turn, tolerance)) continue;
    const auto m = planar_outward_normal(f);
    if (!m || plan) return std::nullopt;  // a second end, or a face the turn does not keep
    // The target's outward normal is the source's inward one turned by the sweep's angle.
    double angle = gp_Vec(d).AngleWithRef(gp_Vec(*m), gp_Vec(a));
    if (angle <= 1e-9) angle += 2 * M_PI;
    gp_Trsf rotation;
    rotation.SetRotation(turn, angle);
    if (std::abs(face_area(f) - face_area(source)) > 1e-6 * face_area(source) ||
        BRepClass_FaceClassifier(f, on_source.Transformed(rotation), tolerance).State() == TopAbs_OUT)
      return std::nullopt;
    plan = SweepPlan{};
    plan->sources = {source}, plan->targets = {f}, plan->direction = d, plan->axis = turn, plan->angle = angle;
  }
  if (plan) plan->verdict.height = gp_Lin(turn).Distance(centre) * plan->angle;  // the centre's path
  return plan;
}

// The faces as one shape: a tapered sweep's end of several faces, for its edges and vertices.
TopoDS_Compound compound_of(const std::vector<TopoDS_Face>& faces) {
  TopoDS_Compound all;
  BRep_Builder builder;
  builder.MakeCompound(all);
  for (const auto& f : faces) builder.Add(all, f);
  return all;
}

// The edges of `face` on `end`, or none.
std::vector<TopoDS_Edge> edges_on(const TopoDS_Face& face, const TopoDS_Shape& end) {
  TopTools_IndexedMapOfShape end_edges;
  TopExp::MapShapes(end, TopAbs_EDGE, end_edges);
  std::vector<TopoDS_Edge> out;
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next())
    if (end_edges.Contains(ex.Current()) &&
        std::none_of(out.begin(), out.end(), [&](const TopoDS_Edge& e) { return e.IsSame(ex.Current()); }))
      out.push_back(TopoDS::Edge(ex.Current()));
  return out;
}

// Does the linking face bridge the two ends: one edge on each, every other edge running from a
// vertex of one end to a vertex of the other?
bool bridges(const TopoDS_Face& face, const TopoDS_Face& source, const TopoDS_Shape& target) {
  if (edges_on(face, source).size() != 1 || edges_on(face, target).size() != 1) return false;
  TopTools_IndexedMapOfShape on_source, on_target;
  TopExp::MapShapes(source, TopAbs_VERTEX, on_source);
  TopExp::MapShapes(target, TopAbs_VERTEX, on_target);
  TopTools_IndexedMapOfShape end_edges;
  TopExp::MapShapes(source, TopAbs_EDGE, end_edges);
  TopExp::MapShapes(target, TopAbs_EDGE, end_edges);
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
    if (end_edges.Contains(ex.Current())) continue;
    const TopoDS_Edge e = TopoDS::Edge(ex.Current());
    const TopoDS_Vertex a = TopExp::FirstVertex(e), b = TopExp::LastVertex(e);
    if (!((on_source.Contains(a) && on_target.Contains(b)) || (on_source.Contains(b) && on_target.Contains(a)))) return false;
  }
  return true;
}

// The edge's unit tangent at its vertex `v`, pointing away from it along the edge.
gp_Vec leaving(const TopoDS_Edge& e, const TopoDS_Vertex& v) {
  BRepAdaptor_Curve c(e);
  const double u = BRep_Tool::Parameter(v, e);
  gp_Pnt p;
  gp_Vec t;
  c.D1(u, p, t);
  if (t.Magnitude() < 1e-12) return gp_Vec(0, 0, 0);
  const bool at_end = std::abs(u - c.LastParameter()) < std::abs(u - c.FirstParameter());
  return (at_end ? -t : t).Normalized();
}

// The sides of a sweep: each chain of the solid's edges from a vertex of the source to one of
// the target, through vertices on neither end (where a periodic face's seam splits an arc in
// two, or a neighbour's edge meets the side). Seams are no sides: a ring's seam crosses it.
using EdgeChain = std::vector<TopoDS_Edge>;

std::vector<EdgeChain> side_chains(const TopoDS_Shape& solid, const std::vector<TopoDS_Face>& sources,
                                   const std::vector<TopoDS_Face>& targets) {
  TopTools_IndexedMapOfShape on_source, on_target, end_edges;
  for (const auto& f : sources) TopExp::MapShapes(f, TopAbs_VERTEX, on_source), TopExp::MapShapes(f, TopAbs_EDGE, end_edges);
  for (const auto& f : targets) TopExp::MapShapes(f, TopAbs_VERTEX, on_target), TopExp::MapShapes(f, TopAbs_EDGE, end_edges);
  TopTools_IndexedDataMapOfShapeListOfShape edges_at, faces_of;
  TopExp::MapShapesAndUniqueAncestors(solid, TopAbs_VERTEX, TopAbs_EDGE, edges_at);  // each edge once: no side twice
  TopExp::MapShapesAndAncestors(solid, TopAbs_EDGE, TopAbs_FACE, faces_of);
  // A seam (a periodic face's edge onto itself) runs across the sweep's sides, not along one.
  auto seam = [&](const TopoDS_Edge& e) {
    for (const auto& f : faces_of.FindFromKey(e))
      if (BRep_Tool::IsClosed(e, TopoDS::Face(f))) return true;
    return false;
  };
  auto side = [&](const TopoDS_Shape& e) {
    return !end_edges.Contains(e) && !BRep_Tool::Degenerated(TopoDS::Edge(e)) && !seam(TopoDS::Edge(e));
  };
  std::vector<EdgeChain> out;
  for (int v = 1; v <= on_source.Extent(); ++v) {
    const int index = edges_at.FindIndex(on_source(v));
    if (index == 0) continue;
    for (const auto& first : edges_at(index)) {
      if (!side(first)) continue;
      TopoDS_Edge e = TopoDS::Edge(first);
      TopoDS_Vertex at = TopoDS::Vertex(on_source(v));
      EdgeChain chain;
      for (int steps = 0; steps < 64; ++steps) {  // (a chain of 64 edges is no side)
        chain.push_back(e);
        const TopoDS_Vertex a = TopExp::FirstVertex(e), b = TopExp::LastVertex(e);
        at = a.IsSame(at) ? b : a;
        if (on_target.Contains(at)) {
          out.push_back(std::move(chain));
          break;
        }
        if (on_source.Contains(at)) break;
        // On from `at`: the one side edge there, or where a neighbour's edge meets the side (its
        // top edge imprinted across this volume's side), the one going straight on (within 30
        // degrees); else it is no chain.
        std::vector<TopoDS_Edge> next;
        for (const auto& g : edges_at.FindFromKey(at))
          if (side(g) && !g.IsSame(e) && std::none_of(next.begin(), next.end(), [&](const TopoDS_Edge& n) { return n.IsSame(g); }))
            next.push_back(TopoDS::Edge(g));
        if (next.size() > 1) {
          const gp_Vec arriving = -leaving(e, at);
          std::erase_if(next, [&](const TopoDS_Edge& g) { return leaving(g, at).Dot(arriving) < std::cos(M_PI / 6); });
        }
        if (next.size() != 1) break;
        e = next[0];
      }
    }
  }
  return out;
}

// Is the face planar with four edges, each as long as its opposite: one that maps into a grid
// of even rows whatever the size?
bool maps_evenly(const TopoDS_Face& face) {
  TopTools_IndexedMapOfShape wires;
  TopExp::MapShapes(face, TopAbs_WIRE, wires);
  if (wires.Extent() != 1 || !planar_outward_normal(face)) return false;
  std::vector<double> length;  // round the wire in order
  for (BRepTools_WireExplorer w(TopoDS::Wire(wires(1)), face); w.More(); w.Next())
    length.push_back(GCPnts_AbscissaPoint::Length(BRepAdaptor_Curve(w.Current())));
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-3 * std::max(a, b); };
  return length.size() == 4 && same(length[0], length[2]) && same(length[1], length[3]);
}

// Where a planar face perpendicular to `d` lies along it.
double level(const TopoDS_Face& f, const gp_Dir& d) {
  const gp_Pnt p = BRep_Tool::Pnt(TopExp::FirstVertex(TopoDS::Edge(TopExp_Explorer(f, TopAbs_EDGE).Current())));
  return p.XYZ().Dot(d.XYZ());
}

// The curves two or more of `faces` share, each once.
std::vector<TopoDS_Edge> common_curves(const std::vector<TopoDS_Face>& faces) {
  std::vector<std::pair<TopoDS_Edge, int>> out;  // with how many faces it bounds
  std::map<const TopoDS_TShape*, std::size_t> at;
  for (const auto& f : faces) {
    TopTools_IndexedMapOfShape edges;
    TopExp::MapShapes(f, TopAbs_EDGE, edges);
    for (int i = 1; i <= edges.Extent(); ++i) {
      const TopoDS_Edge& e = TopoDS::Edge(edges(i));
      if (BRep_Tool::Degenerated(e)) continue;
      const auto [it, fresh] = at.try_emplace(e.TShape().get(), out.size());
      if (fresh) out.emplace_back(e, 0);
      ++out[it->second].second;
    }
  }
  std::vector<TopoDS_Edge> common;
  for (const auto& [e, n] : out)
    if (n > 1) common.push_back(e);
  return common;
}

// Do the faces of a curved end join into one sheet over the sources, as a line along `d` from
// them meets it once? Each curve of the end that is not between two of its faces must lie
// straight along `d` above the sources' outline (one inside it: the edge of a step, whose wall a
// line along the sweep would run up).
bool end_is_one_sheet(const std::vector<TopoDS_Face>& end, const std::vector<TopoDS_Face>& sources, const gp_Dir& d, double base) {
  const auto common = common_curves(end);
  std::unordered_set<const TopoDS_TShape*> inner;
  for (const auto& e : common) inner.insert(e.TShape().get());
  for (const auto& f : end)
    for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
      if (BRep_Tool::Degenerated(e) || BRep_Tool::IsClosed(e, f) || inner.count(e.TShape().get())) continue;  // (a seam)
      const BRepAdaptor_Curve c(e);
      const gp_Pnt mid = c.Value((c.FirstParameter() + c.LastParameter()) / 2);
      const gp_Pnt below = mid.Translated(-gp_Vec(d) * (gp_Vec(mid.XYZ()).Dot(gp_Vec(d)) - base));
      const double tolerance = 1e-6 * std::max(1.0, gp_Vec(mid.XYZ()).Magnitude());
      if (std::none_of(sources.begin(), sources.end(), [&](const TopoDS_Face& s) {
            return BRepClass_FaceClassifier(s, below, tolerance).State() == TopAbs_ON;
          }))
        return false;
    }
  return true;
}

// Five points along an edge, its ends and its quarters (a closed circle's ends and middle alone
// can lie at one level along a direction across it).
std::array<gp_Pnt, 5> points_on(const TopoDS_Edge& e) {
  const BRepAdaptor_Curve c(e);
  std::array<gp_Pnt, 5> p;
  for (int k = 0; k < 5; ++k) p[k] = c.Value(c.FirstParameter() + (c.LastParameter() - c.FirstParameter()) * k / 4);
  return p;
}

// The level of an edge along `d` when all of it lies at one, else none.
std::optional<double> edge_level(const TopoDS_Edge& e, const gp_Dir& d, double tolerance) {
  const auto p = points_on(e);
  const double a = p[0].XYZ().Dot(d.XYZ());
  for (const auto& q : p)
    if (std::abs(q.XYZ().Dot(d.XYZ()) - a) > tolerance) return std::nullopt;
  return a;
}

// Does `e` run straight along `d` (all of it on one line along it)?
bool runs_along(const TopoDS_Edge& e, const gp_Dir& d, double tolerance) {
  const auto p = points_on(e);
  return std::all_of(p.begin(), p.end(), [&](const gp_Pnt& q) { return gp_Vec(p[0], q).Crossed(gp_Vec(d)).Magnitude() <= tolerance; });
}

// A linking face of a sweep along `d` with a curve neither on an end, nor along the sweep, nor at
// one level along it (a row of nodes across the side): the sweep's columns could not follow it
// (a neighbour's rounded corner imprinted on the side). None when every linking face is so.
std::optional<TopoDS_Face> side_with_curve_across(const std::vector<TopoDS_Face>& linking, const std::vector<TopoDS_Face>& ends,
                                                  const gp_Dir& d, double tolerance) {
  TopTools_IndexedMapOfShape on_ends;
  for (const auto& f : ends) TopExp::MapShapes(f, TopAbs_EDGE, on_ends);
  for (const auto& f : linking)
    for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
      if (BRep_Tool::Degenerated(e) || on_ends.Contains(e) || runs_along(e, d, tolerance) || edge_level(e, d, tolerance)) continue;
      return f;
    }
  return std::nullopt;
}

// A linking face's lower and upper edges in a tapered sweep along `d` from `source` to `target`:
// those on an end or at one level on another linking face (a joint), at two levels, the face's
// other edges each from a vertex of the ones to a vertex of the others (or seams); none when the
// face's edges are not so. A face between the ends (a boss's cylinder and the fillet flaring
// from its foot) stands on the one under it, so the faces stack from end to end.
using LevelEdges = std::pair<std::vector<TopoDS_Edge>, std::vector<TopoDS_Edge>>;
std::optional<LevelEdges> lower_and_upper(const TopoDS_Face& face, const TopoDS_Face& source, const TopoDS_Shape& target,
                                          const gp_Dir& d, double tolerance) {
  TopTools_IndexedMapOfShape end_edges;
  TopExp::MapShapes(source, TopAbs_EDGE, end_edges);
  TopExp::MapShapes(target, TopAbs_EDGE, end_edges);
  std::vector<std::pair<double, std::vector<TopoDS_Edge>>> levels;  // at most two
  std::vector<TopoDS_Edge> others;
  TopTools_IndexedMapOfShape seen;
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge e = TopoDS::Edge(ex.Current());
    if (BRep_Tool::Degenerated(e) || seen.Contains(e)) continue;
    seen.Add(e);
    if (BRep_Tool::IsClosed(e, face)) continue;  // a seam runs along
    const auto at = edge_level(e, d, tolerance);
    if (!at) {
      others.push_back(e);
      continue;
    }
    auto same = std::find_if(levels.begin(), levels.end(), [&](const auto& l) { return std::abs(l.first - *at) <= tolerance; });
    if (same == levels.end()) levels.push_back({*at, {e}});
    else same->second.push_back(e);
  }
  if (levels.size() != 2) return std::nullopt;
  TopTools_IndexedMapOfShape low, high;
  for (const auto& e : levels[0].second) TopExp::MapShapes(e, TopAbs_VERTEX, low);
  for (const auto& e : levels[1].second) TopExp::MapShapes(e, TopAbs_VERTEX, high);
  for (const auto& e : others) {
    const TopoDS_Vertex a = TopExp::FirstVertex(e), b = TopExp::LastVertex(e);
    if (!((low.Contains(a) && high.Contains(b)) || (low.Contains(b) && high.Contains(a)))) return std::nullopt;
  }
  // Lower is the one towards the source (d points from it into the volume).
  const double source_level = level(source, d);
  if (std::abs(levels[0].first - source_level) > std::abs(levels[1].first - source_level)) std::swap(levels[0], levels[1]);
  return LevelEdges{levels[0].second, levels[1].second};
}

// Do a tapered sweep's linking faces stack from its source to its target: each face's lower edges
// on the source or the upper edges of the faces under it, its upper edges on the target or the
// lower edges of the faces over it?
bool faces_stack(const std::vector<TopoDS_Face>& linking, const TopoDS_Face& source, const TopoDS_Shape& target, const gp_Dir& d,
                 double tolerance) {
  TopTools_IndexedMapOfShape on_source, on_target;
  TopExp::MapShapes(source, TopAbs_EDGE, on_source);
  TopExp::MapShapes(target, TopAbs_EDGE, on_target);
  std::map<const TopoDS_TShape*, int> lowers, uppers;  // joint edge -> faces it is a lower / upper edge of
  for (const auto& f : linking) {
    const auto ends = lower_and_upper(f, source, target, d, tolerance);
    if (!ends) return false;
    for (const auto& e : ends->first)
      if (!on_source.Contains(e)) ++lowers[e.TShape().get()];
    for (const auto& e : ends->second)
      if (!on_target.Contains(e)) ++uppers[e.TShape().get()];
  }
  return lowers == uppers && std::all_of(lowers.begin(), lowers.end(), [](const auto& l) { return l.second == 1; });
}

// A rotational plan's verdict: sweepable, from its source to its target.
void describe_turn(SweepPlan& plan, const EntityIds& ids, int volume_id) {
  SweepVerdict& v = plan.verdict;
  v.volume_id = volume_id, v.sweepable = true, v.scheme = "sweep";
  v.source_surface = ids.id(EntityKind::Surface, plan.sources[0]);
  v.target_surface = ids.id(EntityKind::Surface, plan.targets[0]);
  v.source_surfaces = {v.source_surface}, v.target_surfaces = {v.target_surface};
  v.direction = {plan.direction.X(), plan.direction.Y(), plan.direction.Z()};
}

// How far apart two faces' levels along a sweep may be and still count as one level: 1e-7 of the
// solid's box diagonal. Axes of turned faces are matched 1e3 times more loosely.
double level_tolerance(const TopoDS_Shape& solid) {
  Bnd_Box box;
  BRepBndLib::Add(solid, box);
  return 1e-7 * std::sqrt(box.SquareExtent());
}

// `first`, when given, is tried first as the source: a box maps from the first face tried.
SweepPlan plan_sweep(const TopoDS_Shape& solid, const EntityIds& ids, int volume_id, const TopoDS_Face* first = nullptr) {
  SweepPlan best;
  best.verdict.volume_id = volume_id;
  best.verdict.scheme = "none";
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  const double tolerance = level_tolerance(solid);
  int best_passing = -1;
  double best_source_area = 0;
  bool best_stacked = false;  // the best is a tapered sweep whose linking faces stack
  std::vector<int> order(faces.Extent());
  std::iota(order.begin(), order.end(), 1);
  if (first && faces.Contains(*first)) std::rotate(order.begin(), order.begin() + (faces.FindIndex(*first) - 1), order.begin() + faces.FindIndex(*first));
  for (int i : order) {
    const auto n = planar_outward_normal(TopoDS::Face(faces(i)));
    if (!n) continue;
    const gp_Dir d = n->Reversed();  // into the volume
    const double base = level(TopoDS::Face(faces(i)), d);
    std::vector<TopoDS_Face> sources, targets, slanted;  // slanted: linking faces not along d
    std::vector<TopoDS_Face> facing;                      // planar faces facing along d, at any level
    int passing = 0;
    std::string broken, uneven;  // uneven: a face facing along d off the targets' level
    for (int j = 1; j <= faces.Extent(); ++j) {
      const TopoDS_Face f = TopoDS::Face(faces(j));
      const auto m = planar_outward_normal(f);
      bool ok = true;
      if (m && m->Dot(d) < -1 + 1e-9) {
        ok = std::abs(level(f, d) - base) <= tolerance;
        if (ok) sources.push_back(f);
      } else if (m && m->Dot(d) > 1 - 1e-9) {
        facing.push_back(f);
        if (!targets.empty() && std::abs(level(f, d) - level(targets[0], d)) > tolerance) {
          if (uneven.empty()) uneven = surface_name(ids, f);
          continue;
        }
        targets.push_back(f);
      } else if (!face_contains_direction(f, d)) {
        slanted.push_back(f);
        continue;
      }
      if (ok && j != i) ++passing;
      if (!ok && broken.empty()) broken = surface_name(ids, f);
    }
    // A curved end: slanted faces that each look along the sweep, with the planar faces facing
    // it at any level (a blind hole's drilled tip in a flat end), none meeting a source (where
    // one did, the hexes there would have no height).
    auto meets_a_source = [&](const TopoDS_Face& f) {
      return std::any_of(sources.begin(), sources.end(), [&](const TopoDS_Face& s) { return !edges_on(f, s).empty(); });
    };
    std::vector<TopoDS_Face> end = facing;
    end.insert(end.end(), slanted.begin(), slanted.end());
    const bool curved = !slanted.empty() && broken.empty() &&
                        std::all_of(slanted.begin(), slanted.end(), [&](const TopoDS_Face& f) { return faces_along(f, d); }) &&
                        std::none_of(end.begin(), end.end(), meets_a_source) && (end.size() == 1 || end_is_one_sheet(end, sources, d, base));
    if (curved) passing += int(end.size() - targets.size()), targets = end;
    if (!curved && broken.empty() && !uneven.empty()) broken = uneven;
    // Slanted linking faces make the sweep tapered, if every linking face bridges the two ends,
    // or the faces stack from one end to the other.
    // (The linking faces: all but the ends.)
    std::vector<TopoDS_Face> linking, ends = sources;
    ends.insert(ends.end(), targets.begin(), targets.end());
    for (int j = 1; j <= faces.Extent(); ++j) {
      const TopoDS_Face f = TopoDS::Face(faces(j));
      if (std::none_of(ends.begin(), ends.end(), [&](const TopoDS_Face& g) { return g.IsSame(f); })) linking.push_back(f);
    }
    bool tapered = false, stacked = false;
    if (!slanted.empty() && !curved) {
      // (From one face: to one, or to several side by side, whose common curves then split it.)
      tapered = broken.empty() && sources.size() == 1 && !targets.empty();
      const TopoDS_Compound end = compound_of(targets);
      if (tapered && !std::all_of(linking.begin(), linking.end(), [&](const TopoDS_Face& f) { return bridges(f, sources[0], end); }))
        tapered = stacked = faces_stack(linking, sources[0], end, d, 1e3 * tolerance);
      if (tapered) passing += int(slanted.size());
      else if (broken.empty()) broken = surface_name(ids, slanted[0]);
    }
    if (broken.empty() && !tapered)
      if (const auto across = side_with_curve_across(linking, ends, d, 1e3 * tolerance))
        broken = surface_name(ids, *across) + " has a curve across the sweep (neither along it nor at one level)";
    double source_area = 0, target_area = 0;
    for (const auto& f : sources) source_area += face_area(f);
    for (const auto& f : targets) target_area += face_area(f);
    if (targets.empty() && broken.empty()) broken = "no planar target opposite";
    if (broken.empty() && !tapered && !curved &&
        std::abs(source_area - target_area) > 1e-6 * source_area + outline_band(sources) + outline_band(targets))
      broken = surface_name(ids, targets[0]) + " (target) differs from the source in area";
    // A tapered sweep goes from its larger end, whose curves' intervals then serve the smaller.
    // A straight sweep beats a tapered one (an extruded trapezoid sweeps either way).
    const bool larger_end = tapered && broken.empty() && best.tapered && best.verdict.sweepable &&
                            passing == best_passing && source_area > best_source_area * (1 + 1e-9);
    const bool straight = !tapered && !curved && broken.empty() && (best.tapered || best.curved_target) &&
                          passing == best_passing;
    // And any sweep beats a stacked one (a rod chamfered at its end sweeps onto the chamfer and
    // the disc inside it as one curved end, the same from either half of it cut through).
    const bool over_stacked = best_stacked && !stacked && broken.empty() && best.verdict.sweepable && passing == best_passing;
    if (passing <= best_passing && !(broken.empty() && !best.verdict.sweepable) && !larger_end && !straight && !over_stacked) continue;
    best_passing = passing, best_source_area = source_area, best_stacked = stacked && broken.empty();
    best.sources = sources, best.targets = targets, best.direction = d, best.tapered = tapered;
    best.curved_target = curved;
    const TopoDS_Face& source = TopoDS::Face(faces(i));
    best.verdict.source_surface = ids.id(EntityKind::Surface, source);
    best.verdict.target_surface = targets.empty() ? 0 : ids.id(EntityKind::Surface, targets[0]);
    best.verdict.source_surfaces.clear(), best.verdict.target_surfaces.clear();
    for (const auto& f : sources) best.verdict.source_surfaces.push_back(ids.id(EntityKind::Surface, f));
    for (const auto& f : targets) best.verdict.target_surfaces.push_back(ids.id(EntityKind::Surface, f));
    best.verdict.direction = {d.X(), d.Y(), d.Z()};
    if (broken.empty()) {
      double far = curved ? -1e300 : level(targets[0], d);  // a curved end's deepest
      for (const auto& f : targets)
        if (curved) far = std::max(far, reach(f, d));
      best.verdict.height = far - base;
      best.verdict.sweepable = true;
      best.verdict.reason.clear();
      bool mapped = faces.Extent() == 6 && !curved;  // (an end at a slant sweeps, and may sweep straight)
      for (int j = 1; j <= faces.Extent() && mapped; ++j) {
        TopTools_IndexedMapOfShape edges;
        TopExp::MapShapes(faces(j), TopAbs_EDGE, edges);
        mapped = planar_outward_normal(TopoDS::Face(faces(j))).has_value() && edges.Extent() == 4;
      }
      best.verdict.scheme = mapped ? "map" : "sweep";
      if (mapped && !tapered) break;
    } else {
      best.verdict.reason = "volume " + std::to_string(volume_id) + " cannot be swept: from " +
                            surface_name(ids, source) + " along its normal, " + broken + " is not parallel to the sweep";
      if (broken.rfind("no planar", 0) == 0 || broken.find("(target)") != std::string::npos || broken.find(" across the sweep") != std::string::npos)
        best.verdict.reason = "volume " + std::to_string(volume_id) + " cannot be swept from " + surface_name(ids, source) +
                              ": " + broken;
    }
  }
  if (best_passing < 0)
    best.verdict.reason = "volume " + std::to_string(volume_id) + " cannot be swept: it has no planar surface";
  // No straight sweep, or one from faces that do not map, or one onto a curved end: a bend,
  // turned about the axis of one of its faces? (A bar bent a quarter turn also sweeps straight
  // across its bend, from a quarter ring: 0.794 against 1.000 turned from its rectangular
  // section; half the ring round the shared screw's head sweeps straight down onto its rounded
  // underside, 0.730 / 0.910, the other half not at all, where turned both do.)
  const bool straight_maps = best.verdict.sweepable && std::all_of(best.sources.begin(), best.sources.end(), maps_evenly);
  std::vector<gp_Ax1> axes;
  for (int j = 1; j <= faces.Extent(); ++j)
    if (const auto a = revolution_axis(TopoDS::Face(faces(j))))
      if (std::none_of(axes.begin(), axes.end(), [&](const gp_Ax1& b) { return same_axis(*a, b, 1e3 * tolerance); }))
        axes.push_back(*a);
  for (int i = 1; i <= faces.Extent() && !straight_maps; ++i) {
    std::optional<SweepPlan> turned;
    for (std::size_t k = 0; k < axes.size() && !turned; ++k)
      turned = rotational_plan(TopoDS::Face(faces(i)), axes[k], faces, 1e3 * tolerance);
    if (!turned || (best.verdict.sweepable && !best.curved_target && !maps_evenly(turned->sources[0]))) continue;
    best = std::move(*turned);
    describe_turn(best, ids, volume_id);
  }
  return best;
}

// The plan the other way round, from its target to its source; nothing for a many-to-one sweep
// or one onto a curved target (its source would not be planar).
std::optional<SweepPlan> reversed(const SweepPlan& plan, const TopoDS_Shape& solid, const EntityIds& ids) {
  if (plan.sources.size() != 1 || plan.targets.size() != 1 || plan.curved_target) return std::nullopt;
  if (plan.axis) {
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(solid, TopAbs_FACE, faces);
    auto back = rotational_plan(plan.targets[0], plan.axis, faces, 1e3 * level_tolerance(solid));
    if (back) describe_turn(*back, ids, plan.verdict.volume_id);
    return back;
  }
  SweepPlan back = plan;
  std::swap(back.sources, back.targets);
  back.direction.Reverse();
  SweepVerdict& v = back.verdict;
  std::swap(v.source_surface, v.target_surface);
  std::swap(v.source_surfaces, v.target_surfaces);
  for (auto& c : v.direction) c = -c;
  return back;
}

// A structured grid on a planar face of four sides whose opposite sides have equal intervals
// (transfinite interpolation of the boundary), or nothing. A side is an edge, or edges joined
// where the outline runs on within kFlatTurn (a neighbour's vertex imprinted on it: a strip at
// 45 degrees split on one side, its other side given as many intervals and the split side's
// nodes, maps in parallelograms; paved, 0.016).
std::optional<QuadMesh> structured_face_mesh(const TopoDS_Face& face, const Intervals& intervals) {
  const auto found = planar_outward_normal(face) ? face_outline(face, intervals) : std::nullopt;
  if (!found) return std::nullopt;
  const auto& outline = found->points;
  const auto& segment_edge = found->segment_edge;
  std::vector<int> corners = found->joints;
  if (corners.size() != 4) {
    corners = outline_corners(*found);
    // Straight edges only: the pump cover's quarter section, its arcs joined at flat vertices,
    // mapped with the nodes along its sides spaced unlike each other's (0.844 / 0.943 -> 0.586 /
    // 0.822, 100 hexes under a hundredth in edge ratio).
    for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More() && corners.size() == 4; ex.Next())
      if (BRepAdaptor_Curve(TopoDS::Edge(ex.Current())).GetType() != GeomAbs_Line) corners.clear();
  }
  if (corners.size() != 4) return std::nullopt;
  const auto side = outline_sides(*found, corners);  // outline indices along each side, corner to corner
  const int ni = int(side[0].size()) - 1, nj = int(side[1].size()) - 1;
  if (int(side[2].size()) - 1 != ni || int(side[3].size()) - 1 != nj) return std::nullopt;
  // Sides in grid terms: bottom = side 0 (i), right = side 1 (j), top = side 2 reversed, left = side 3 reversed.
  auto bottom = [&](int i) { return outline[side[0][i]].XYZ(); };
  auto right = [&](int j) { return outline[side[1][j]].XYZ(); };
  auto top = [&](int i) { return outline[side[2][ni - i]].XYZ(); };
  auto left = [&](int j) { return outline[side[3][nj - j]].XYZ(); };
  QuadMesh m;
  auto at = [&](int i, int j) { return j * (ni + 1) + i; };
  for (int j = 0; j <= nj; ++j)
    for (int i = 0; i <= ni; ++i) {
      const double u = double(i) / ni, v = double(j) / nj;
      gp_XYZ p = transfinite(u, v, bottom(i), top(i), left(j), right(j), bottom(0), bottom(ni), top(0), top(ni));
      if (i == 0) p = left(j);
      if (i == ni) p = right(j);
      if (j == 0) p = bottom(i);
      if (j == nj) p = top(i);
      m.nodes.push_back({p.X(), p.Y(), p.Z()});
    }
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) m.quads.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  // Each boundary segment with the edge of the outline's segment it is (side k's segment from
  // its node s to s + 1).
  for (int i = 0; i < ni; ++i) m.boundary.push_back({at(i, 0), at(i + 1, 0), segment_edge[side[0][i]]});
  for (int j = 0; j < nj; ++j) m.boundary.push_back({at(ni, j), at(ni, j + 1), segment_edge[side[1][j]]});
  for (int i = 0; i < ni; ++i) m.boundary.push_back({at(i + 1, nj), at(i, nj), segment_edge[side[2][ni - i - 1]]});
  for (int j = 0; j < nj; ++j) m.boundary.push_back({at(0, j + 1), at(0, j), segment_edge[side[3][nj - j - 1]]});
  return m;
}

// Merges nodes closer than `merging` along each axis (a spatial hash over cells of that size).
// `tolerance`, at most that: how near a point must be to a face, curve or level to lie on it.
// (Points within the merging distance taken as on a curve were misplaced: the shared nut's rims
// 2e-5 apart, a curve 2e-5 long between them took the nodes beside it, and its quads went flat.)
class NodeMerger {
 public:
  NodeMerger(double merging, double tolerance) : tol_(merging), geometric_(std::min(tolerance, merging)) {}
  double merging() const { return tol_; }
  double tolerance() const { return geometric_; }
  int add(const MeshPoint& p, std::vector<MeshPoint>& nodes) {
    const auto key = cell(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(hash({key[0] + dx, key[1] + dy, key[2] + dz}));
          if (it == cells_.end()) continue;
          for (int n : it->second) {
            const auto& q = nodes[n];
            if (std::abs(q[0] - p[0]) <= tol_ && std::abs(q[1] - p[1]) <= tol_ && std::abs(q[2] - p[2]) <= tol_) return n;
          }
        }
    nodes.push_back(p);
    cells_[hash(key)].push_back(int(nodes.size() - 1));
    return int(nodes.size() - 1);
  }

 private:
  std::array<long long, 3> cell(const MeshPoint& p) const {
    return {std::llround(p[0] / tol_), std::llround(p[1] / tol_), std::llround(p[2] / tol_)};
  }
  static std::size_t hash(const std::array<long long, 3>& k) {
    return std::size_t(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
  }
  double tol_, geometric_;
  std::unordered_map<std::size_t, std::vector<int>> cells_;
};

// The local side (0..5) of a hex holding both nodes a and b on one of its four lateral sides.
int lateral_side(const Hex& h, int a, int b) {
  for (int s = 0; s < 4; ++s) {
    const auto q = hex_side_nodes(h, s);
    if (std::count(q.begin(), q.end(), a) && std::count(q.begin(), q.end(), b)) return s;
  }
  return -1;
}

struct VolumeMesh {
  std::vector<Hex> hexes;
  std::map<int, std::vector<HexSide>> sides;  // surface id -> sides (hex indices local)
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A planar face's quads turned to `normal` and smoothed, its boundary nodes fixed.
QuadMesh smoothed_planar(QuadMesh m, const MeshPoint& normal) {
  orient_planar_quads(m.nodes, m.quads, normal);
  const auto fixed = boundary_nodes(m);
  smooth_planar_quads(m.nodes, m.quads, fixed, normal);
  return m;
}

// A smoothed planar mesh whose worst quads are at boundary corners two quads split, those corners
// given to one quad each (core/quad_corners.hpp) and smoothed again, if that lifts its worst quad.
// (Only the mesh chosen among a face's candidates: raised so, a paved candidate would pass 0.5
// and beat a submapped one on its mean, with a worse worst: a strip at a 45-degree corner 0.70 ->
// 0.60.)
QuadMesh with_corners_undivided(QuadMesh m, const MeshPoint& normal) {
  const auto fixed = boundary_nodes(m);
  const auto each = planar_quad_qualities(m.nodes, m.quads, normal);
  if (each.empty()) return m;
  const double before = *std::min_element(each.begin(), each.end());
  std::vector<bool> worst;  // the quads within 0.02 of the worst
  for (const double sj : each) worst.push_back(sj <= before + 0.02);
  QuadMesh undivided = m;
  if (undivide_corners(undivided.nodes, undivided.quads, fixed, worst) == 0) return m;
  smooth_planar_quads(undivided.nodes, undivided.quads, fixed, normal);
  return planar_quad_quality(undivided.nodes, undivided.quads, normal).min > before + 1e-9 ? undivided : m;
}

// A planar mesh with its edges swapped round its quads under 0.7 while one swap lifts them, and
// under 0.5 (the quality the hexes must pass) while a pair does (core/quad_swaps.hpp): a tip a cut
// leaves next to a corner of the part, its short side in two intervals, which Gmsh's quads split
// into a ribbon and a quad of 0.455 (bench/random_cuts, slanted, seed 1 trial 77: 0.663
// swapped); the sliced plate's worst hex 0.684 -> 0.791, the L-bracket's 0.688 -> 0.706. (With
// swaps and pairs under 0.8, i02o_m2's worst hex fell 0.543 -> 0.303, its faces rated in their
// plane where its sweeps slant them, and its meshing took 10.9 s against 0.7.)
QuadMesh with_edges_swapped(QuadMesh m, const MeshPoint& normal) {
  swap_edges_round_worst_quads(m.nodes, m.quads, boundary_nodes(m), normal, 0.7, 0.5);
  return m;
}

// A quad mesh of one planar face, smoothed: a structured grid when the face maps with quarter-turn
// corners; the grid of a four-sided face with other corners, or a submapped one, when its worst
// quad is over 0.9 (core/submap.hpp); else the best of that grid (a four-sided face with a 45
// degree corner maps into parallelograms where, paved, a side crowded by a neighbour's nodes gave
// 0.23), the ring round a single hole (core/ring_mesh.hpp: the demo's block halves, mean 0.931 ->
// 0.952), the circle scheme of a face with no hole (core/disk_mesh.hpp: the shared rod 0.920 ->
// 0.954), the triangle scheme of a face of three corners (core/tri_primitive.hpp), Gmsh's quads
// split from a mesh twice as coarse and, when that one has a quad under 0.5, Gmsh's quads. The split one has fewer irregular nodes and mostly the better mean (the shared
// nut 0.947 -> 0.963, mal_ecrou 0.940 -> 0.976, mal_tige 0.939 -> 0.970), but may still hold a
// poor quad where the coarse mesh was poor, so the mesh whose worst quad is better, up to 0.5,
// then whose mean is, is kept; and where its worst quads are at corners the paving split
// between two, with those corners undivided if that lifts its worst (i02o_m2's strip: 0.706 ->
// 0.822, its hexes 0.49992 -> 0.547). Whichever it is, a mesh with a quad under 0.7 then has its
// edges swapped where that lifts its worst quads (with_edges_swapped).
// With `ring_first` (a tapered sweep's source), the ring round a single hole is kept whenever its
// worst quad passes 0.5: its rows stay rows as the sweep moves the hole's wall, where the
// blended moves of a paved mesh's inner nodes tangle them (a hole widening to twice its radius
// through a slab, as i02o_m2's countersink: 0.618 swept from the ring, 0.179 and 0.366 from the
// paved meshes, which the face alone rates better).
QuadMesh planar_face_mesh(const TopoDS_Face& face, const Intervals& intervals, const std::string& name,
                          const MeshPoint& normal, bool rings, bool ring_first = false) {
  auto smoothed = [&](QuadMesh m) { return smoothed_planar(std::move(m), normal); };
  auto grid = structured_face_mesh(face, intervals);
  if (grid && submap_sides(face)) return with_edges_swapped(smoothed(std::move(*grid)), normal);
  using Candidate = std::pair<QuadMesh, QuadQuality>;
  auto rated = [&](QuadMesh m) {
    m = smoothed(std::move(m));
    const auto q = planar_quad_quality(m.nodes, m.quads, normal);
    return Candidate{std::move(m), q};
  };
  // A grid that is square almost everywhere needs no free mesh to compare with.
  std::optional<Candidate> submap;
  if (!grid) grid = submap_face_mesh(face, intervals);
  if (grid) {
    submap = rated(std::move(*grid));
    if (submap->second.min >= 0.9) return std::move(submap->first);
  }
  std::vector<Candidate> candidates;
  // The split mesh first: Gmsh at full size costs about four times as much (half the bench's
  // time), and is only made when the split one has a quad under 0.5. A face whose curves are
  // too short to halve gets no split mesh: the first call then made the full-size one, and where
  // Blossom left triangles in that, the face is halved even so (i03o_m3's plate beside its legs,
  // a 7 mm side at size 3).
  auto first = [&] {
    try {
      return quad_mesh_face(face, intervals, name, Halving::where_two_remain);
    } catch (const ModelError&) {
      return quad_mesh_face(face, intervals, name, Halving::even_to_one);
    }
  };
  QuadMesh split = first();
  const bool subdivided = split.subdivided;
  // The split mesh is smoothed on a thread of its own while the ring and the disk are made and
  // smoothed on this one (no Gmsh in either): on the demo's block halves these two smoothings
  // were half the meshing time.
  std::optional<Candidate> ring, disk;
  on_threads(2, [&](unsigned part) {
    if (part == 1) {
      candidates.push_back(rated(std::move(split)));
      return;
    }
    if (rings)
      if (auto m = ring_face_mesh(face, intervals)) ring = rated(std::move(*m));
    if (auto m = disk_face_mesh(face, intervals)) disk = rated(std::move(*m));
  });
  if (subdivided && candidates[0].second.min < 0.5) {
    try {
      candidates.push_back(rated(quad_mesh_face(face, intervals, name)));
    } catch (const ModelError&) {
      // Blossom left triangles (a piece of the shared bolt's head, cut from its shank): the
      // split mesh stands.
    }
  }
  // A face whose one mesh has a quad under 0.5 gets another candidate. Where a curve was too
  // short to halve, the mesh halved even so, each such curve's two intervals from one segment
  // (a ligament 2.2 thick over the demo's y hole at size 4: Gmsh's row of quads over it was
  // shifted by one node along it, 0.204, which no swap mends; halved, 0.683). Where the
  // full-size mesh failed, Delaunay's, split (below).
  const bool alone_poor = candidates.size() == 1 && candidates[0].second.min < 0.5;
  if (!subdivided && alone_poor) {
    try {
      candidates.push_back(rated(quad_mesh_face(face, intervals, name, Halving::even_to_one)));
    } catch (const ModelError&) {
      // Gmsh failed on it: the first stands.
    }
  }
  // Delaunay's triangles, split the same way, pair otherwise (bench/mesh_quality 0.9579 ->
  // 0.9602: i06o_m6 0.952 -> 0.957, i01o_m1's worst 0.607 -> 0.711); made only between: not
  // where the first split mesh is already as good as any paving here gets (the demo's block
  // halves, 0.97 over 2000 quads each, where it cost a fifth of the meshing time and lost), nor
  // where it has a quad under 0.5 and the full-size one is made (the sliced plate's slabs, 0.45
  // all three, where it doubled the time); but where that one failed, made (i06o_m6's mean
  // 0.958 -> 0.959, i09o_m9's 0.961 -> 0.962).
  const bool between = candidates[0].second.min >= 0.5 && candidates[0].second.mean < 0.97;
  if (subdivided && (between || alone_poor)) {
    try {
      candidates.push_back(rated(quad_mesh_face(face, intervals, name, Halving::where_two_remain, Triangulation::delaunay)));
    } catch (const ModelError&) {
      // Gmsh failed on it: the first stands.
    }
  }
  if (ring_first && ring && ring->second.min >= 0.5) return with_corners_undivided(std::move(ring->first), normal);
  if (submap) candidates.push_back(std::move(*submap));
  if (auto m = tri_primitive_face_mesh(face, intervals)) candidates.push_back(rated(std::move(*m)));
  for (auto* c : {&ring, &disk})
    if (*c) candidates.push_back(std::move(**c));
  // Up to 0.5 the worst quad decides; then a mesh with no thin quad (kThinQuadEdgeRatio)
  // beats one with (a circular segment's disk scheme: strips 0.017 wide across it, their
  // corners square, rated 1: its hexes' edge ratio 0.009, against 0.105 for the paving's,
  // rod cut at y = -1.21, size 1.25); then the mean.
  auto score = [](const QuadQuality& q) { return std::tuple{std::min(q.min, 0.5), q.edge_ratio_min >= kThinQuadEdgeRatio, q.mean}; };
  std::size_t best = 0;
  for (std::size_t k = 1; k < candidates.size(); ++k)
    if (score(candidates[k].second) > score(candidates[best].second)) best = k;
  return with_edges_swapped(with_corners_undivided(std::move(candidates[best].first), normal), normal);
}

// Where lines meet a set of faces: each face's intersector made once, for every line asked of it.
class FirstHits {
 public:
  FirstHits(const std::vector<TopoDS_Face>& faces, double tolerance) : tolerance_(tolerance) {
    for (const auto& f : faces) on_face_.push_back(std::make_unique<IntCurvesFace_Intersector>(f, tolerance));
  }
  // The face the line along `d` from `p` meets first and how far along, or {-1, -1} when it
  // meets none. (A meeting just behind `p`, within the tolerance, gives way to any after it.)
  std::pair<int, double> operator()(const gp_Pnt& p, const gp_Dir& d) {
    std::pair<int, double> first{-1, -1};
    for (std::size_t f = 0; f < on_face_.size(); ++f) {
      auto& face = *on_face_[f];
      face.Perform(gp_Lin(p, d), -tolerance_, Precision::Infinite());
      for (int k = 1; face.IsDone() && k <= face.NbPnt(); ++k)
        if (first.second < 0 || face.WParameter(k) < first.second) first = {int(f), face.WParameter(k)};
    }
    return first;
  }

 private:
  double tolerance_;
  std::vector<std::unique_ptr<IntCurvesFace_Intersector>> on_face_;
};

// The surface ID of the face of `faces` that the line along `d` from `p` meets first, or 0.
int first_along(const std::vector<TopoDS_Face>& faces, const gp_Pnt& p, const gp_Dir& d, double tolerance, const EntityIds& ids) {
  const auto [face, way] = FirstHits(faces, tolerance)(p, d);
  return face < 0 ? 0 : ids.id(EntityKind::Surface, faces[face]);
}

// The source end's mesh, with the source and target surface of each quad. Several faces at
// either end: the source faces are split along the target faces' outlines moved down onto them,
// each piece is meshed on its own, and the pieces' meshes joined where they meet, so the swept
// top layer has mesh lines along every target face's boundary (a many-to-one sweep). Segments on
// the split lines keep their piece's edge; segments on a split edge of the solid get that edge.
struct SourceMesh {
  QuadMesh mesh;
  std::vector<int> source_surface, target_surface;  // per quad
};

// The quads already laid on end faces of volumes swept before, by face: a face shared by two
// volumes (the target of one, the source of the next) gets one mesh, used by both.
using EndMeshes = std::map<const TopoDS_TShape*, QuadMesh>;

// The parameter of p's foot on the edge `c` itself, not on its line or circle past its ends (an
// arc's foot may come a period away from its range: then the nearer end), and p's distance to it.
std::pair<double, double> foot_on_edge(const BRepAdaptor_Curve& c, const gp_Pnt& p) {
  gp_Pnt foot;
  double u = 0;
  ShapeAnalysis_Curve().Project(c, p, Precision::Confusion(), foot, u, false);
  const double first = c.FirstParameter(), last = c.LastParameter();
  if (c.IsPeriodic()) {
    u = ElCLib::InPeriod(u, first, first + c.Period());
    if (u > last) u = u - last < first + c.Period() - u ? last : first;
  }
  u = std::clamp(u, first, last);
  return {u, p.Distance(c.Value(u))};
}

// The mesh of an end face from `meshed`, moved by `shift`, with its boundary segments on the
// face's edges (the edge nearest each segment's midpoint).
QuadMesh reused_mesh(const QuadMesh& meshed, const TopoDS_Face& face, const gp_Vec& shift) {
  QuadMesh m;
  for (const auto& p : meshed.nodes) m.nodes.push_back({p[0] + shift.X(), p[1] + shift.Y(), p[2] + shift.Z()});
  m.quads = meshed.quads;
  std::map<std::pair<int, int>, int> uses;
  for (const auto& q : m.quads)
    for (int c = 0; c < 4; ++c) ++uses[std::minmax(q[c], q[(c + 1) % 4])];
  std::vector<std::pair<TopoDS_Edge, BRepAdaptor_Curve>> edges;
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next())
    if (!BRep_Tool::Degenerated(TopoDS::Edge(ex.Current())))
      edges.emplace_back(TopoDS::Edge(ex.Current()), BRepAdaptor_Curve(TopoDS::Edge(ex.Current())));
  for (const auto& [ends, count] : uses) {
    if (count != 1) continue;
    const auto &a = m.nodes[ends.first], &b = m.nodes[ends.second];
    const gp_Pnt mid((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2);
    double best = 1e300;
    TopoDS_Edge nearest;
    for (const auto& [edge, curve] : edges)  // (on the edge itself: collinear edges, a slab's bottom imprinted by the feet under it)
      if (const double d = foot_on_edge(curve, mid).second; d < best) best = d, nearest = edge;
    m.boundary.push_back({ends.first, ends.second, nearest});
  }
  return m;
}

// A curved target's mesh from a volume meshed before (the far side of an oblique cut, say)
// carried back along `d` onto the source's plane at `base`: dropped along `d` again, its nodes
// land on the mesh they came from.
QuadMesh carried_back(QuadMesh mesh, const gp_Dir& d, double base) {
  for (auto& p : mesh.nodes) {
    const double over = p[0] * d.X() + p[1] * d.Y() + p[2] * d.Z() - base;
    for (int c = 0; c < 3; ++c) p[c] -= over * d.Coord(c + 1);
  }
  return mesh;
}

// The quads of `mesh` whose entry in `surface_of` is `surface`, moved by `shift`, renumbered.
QuadMesh quads_on(const QuadMesh& mesh, const std::vector<int>& surface_of, int surface, const gp_Vec& shift) {
  QuadMesh part;
  std::map<int, int> renumber;
  for (std::size_t qi = 0; qi < mesh.quads.size(); ++qi) {
    if (surface_of[qi] != surface) continue;
    std::array<int, 4> q;
    for (int c = 0; c < 4; ++c) {
      auto [it, fresh] = renumber.try_emplace(mesh.quads[qi][c], int(part.nodes.size()));
      if (fresh) {
        const auto& p = mesh.nodes[mesh.quads[qi][c]];
        part.nodes.push_back({p[0] + shift.X(), p[1] + shift.Y(), p[2] + shift.Z()});
      }
      q[c] = it->second;
    }
    part.quads.push_back(q);
  }
  return part;
}

// `mesh`, laid on a face before it was cut into `pieces`, parted among them: each quad goes to
// the piece none of its corners lies outside of (not the one its centre lies in: a thin quad at
// a sharp tip of a piece bounded by an arc has its centre across the arc's chord), or where
// several are left (its corners all on a curve two pieces share), the one its centre lies in.
// Empty unless every part's outline lies on its piece's edges within `tolerance`, as where the
// volume that laid the mesh split the face along the same curves (the two halves of a nut
// chamfered alike at both ends); a cut across quads fails that.
std::vector<QuadMesh> parted_mesh(const QuadMesh& mesh, const std::vector<TopoDS_Face>& pieces, double tolerance) {
  std::vector<Bnd_Box> boxes(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) BRepBndLib::Add(pieces[i], boxes[i]), boxes[i].Enlarge(tolerance);
  auto inside = [&](std::size_t i, const gp_Pnt& p) {
    return !boxes[i].IsOut(p) && BRepClass_FaceClassifier(pieces[i], p, tolerance).State() != TopAbs_OUT;
  };
  std::vector<std::vector<bool>> on(mesh.nodes.size());  // node -> in or on each piece
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    for (std::size_t i = 0; i < pieces.size(); ++i) on[n].push_back(inside(i, gp_Pnt(mesh.nodes[n][0], mesh.nodes[n][1], mesh.nodes[n][2])));
  std::vector<int> piece_of(mesh.quads.size(), -1);
  for (std::size_t qi = 0; qi < mesh.quads.size(); ++qi) {
    std::vector<std::size_t> left;
    for (std::size_t i = 0; i < pieces.size(); ++i)
      if (std::all_of(mesh.quads[qi].begin(), mesh.quads[qi].end(), [&](int k) { return bool(on[k][i]); })) left.push_back(i);
    gp_XYZ centre(0, 0, 0);
    for (int k : mesh.quads[qi]) centre += gp_XYZ(mesh.nodes[k][0], mesh.nodes[k][1], mesh.nodes[k][2]) / 4;
    for (std::size_t i : left)
      if (left.size() == 1 || BRepClass_FaceClassifier(pieces[i], gp_Pnt(centre), tolerance).State() == TopAbs_IN) {
        piece_of[qi] = int(i);
        break;
      }
    if (piece_of[qi] < 0) return {};
  }
  std::vector<QuadMesh> parts;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    QuadMesh part = quads_on(mesh, piece_of, int(i), gp_Vec(0, 0, 0));
    if (part.quads.empty()) return {};
    std::vector<BRepAdaptor_Curve> edges;
    for (TopExp_Explorer ex(pieces[i], TopAbs_EDGE); ex.More(); ex.Next())
      if (!BRep_Tool::Degenerated(TopoDS::Edge(ex.Current()))) edges.emplace_back(TopoDS::Edge(ex.Current()));
    std::map<std::pair<int, int>, int> uses;
    for (const auto& q : part.quads)
      for (int c = 0; c < 4; ++c) ++uses[std::minmax(q[c], q[(c + 1) % 4])];
    for (const auto& [ends, count] : uses)
      for (int n : {ends.first, ends.second}) {
        if (count != 1) continue;
        const gp_Pnt p(part.nodes[n][0], part.nodes[n][1], part.nodes[n][2]);
        if (std::none_of(edges.begin(), edges.end(), [&](const BRepAdaptor_Curve& c) { return foot_on_edge(c, p).second <= tolerance; }))
          return {};
      }
    parts.push_back(std::move(part));
  }
  return parts;
}

// Curves of `solid` across a straight sweep part of the way along it whose shadow on the source
// lies on its outline (a neighbour's edge imprinted on a side: the row of nodes along it starts
// at the source), each carried onto the source's plane.
std::vector<TopoDS_Edge> rows_on_sides(const SweepPlan& plan, const TopoDS_Shape& solid, double tolerance) {
  std::vector<TopoDS_Edge> rows;
  if (plan.tapered || plan.axis || plan.curved_target || plan.sources.size() != 1) return rows;
  const double base = level(plan.sources[0], plan.direction), h = plan.verdict.height;
  TopTools_IndexedMapOfShape on_ends;
  for (const auto* ends : {&plan.sources, &plan.targets})
    for (const auto& f : *ends) TopExp::MapShapes(f, TopAbs_EDGE, on_ends);
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(solid, TopAbs_EDGE, edges);
  for (int i = 1; i <= edges.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(edges(i));
    if (on_ends.Contains(e) || BRep_Tool::Degenerated(e)) continue;
    const auto at = edge_level(e, plan.direction, tolerance);
    if (!at) continue;
    const double a = *at - base;
    if (std::min(std::abs(a), std::abs(a - h)) <= tolerance) continue;
    gp_Trsf down;
    down.SetTranslation(-gp_Vec(plan.direction) * a);
    const TopoDS_Edge flat = TopoDS::Edge(BRepBuilderAPI_Transform(e, down, true).Shape());
    if (BRepClass_FaceClassifier(plan.sources[0], edge_midpoint(flat), tolerance).State() == TopAbs_ON) rows.push_back(flat);
  }
  return rows;
}

// Those of `points` that lie on `e`, in order from its first vertex to its last, when the first
// and the last are its vertices; else none.
std::vector<gp_Pnt> points_along(const TopoDS_Edge& e, const std::vector<gp_Pnt>& points, double tolerance) {
  Bnd_Box box;
  BRepBndLib::Add(e, box);
  box.Enlarge(tolerance);
  const BRepAdaptor_Curve curve(e);
  std::vector<std::pair<double, gp_Pnt>> on;  // by parameter along e
  for (const auto& q : points) {
    if (box.IsOut(q)) continue;
    gp_Pnt foot;
    double u = 0;
    if (ShapeAnalysis_Curve().Project(curve, q, tolerance, foot, u, false) <= tolerance) on.emplace_back(u, q);
  }
  std::sort(on.begin(), on.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  // Points within the tolerance of one another are one (the shared nut's hole: a vertex carried
  // up beside the rim's own, 2e-5 from it).
  on.erase(std::unique(on.begin(), on.end(), [&](const auto& x, const auto& y) { return x.second.Distance(y.second) <= tolerance; }), on.end());
  if (on.size() < 2) return {};
  const gp_Pnt first = BRep_Tool::Pnt(TopExp::FirstVertex(e)), last = BRep_Tool::Pnt(TopExp::LastVertex(e));
  if (on.front().second.Distance(first) > tolerance) std::reverse(on.begin(), on.end());
  if (on.front().second.Distance(first) > tolerance || on.back().second.Distance(last) > tolerance) return {};
  std::vector<gp_Pnt> along;
  for (const auto& [u, q] : on) along.push_back(q);
  return along;
}

SourceMesh source_mesh(const SweepPlan& plan, const TopoDS_Shape& solid, const EntityIds& ids, const Intervals& intervals,
                       double merging, double tolerance, EndMeshes& meshed, bool rings) {
  const MeshPoint normal{plan.direction.X(), plan.direction.Y(), plan.direction.Z()};
  const std::string name = surface_name(ids, plan.sources[0]);
  const gp_Vec up = gp_Vec(plan.direction) * plan.verdict.height;
  SourceMesh out;
  // A source not meshed before is split where rows of nodes along its sides start: along a
  // neighbour's edge part of the way up a side, or from a vertex of the target's outline that
  // the source's lacks (the target moved down splits it then, as in a many-to-one sweep).
  const bool fresh = !meshed.count(plan.sources[0].TShape().get());
  const auto rows = fresh ? rows_on_sides(plan, solid, tolerance) : std::vector<TopoDS_Edge>{};
  bool target_has_more = false;
  if (fresh && plan.sources.size() == 1 && plan.targets.size() == 1 && !plan.tapered && !plan.axis && !plan.curved_target) {
    TopTools_IndexedMapOfShape below;
    TopExp::MapShapes(plan.sources[0], TopAbs_VERTEX, below);
    for (TopExp_Explorer ex(plan.targets[0], TopAbs_VERTEX); ex.More() && !target_has_more; ex.Next()) {
      const gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(ex.Current())).Translated(-up);
      bool matched = false;
      for (int i = 1; i <= below.Extent() && !matched; ++i) matched = BRep_Tool::Pnt(TopoDS::Vertex(below(i))).Distance(p) <= tolerance;
      target_has_more = !matched;
    }
  }
  // Remembers the mesh on each end face for the volumes still to come.
  auto remember = [&] {
    for (const auto& f : plan.sources)
      meshed[f.TShape().get()] = quads_on(out.mesh, out.source_surface, ids.id(EntityKind::Surface, f), gp_Vec(0, 0, 0));
    for (const auto& f : plan.targets)
      meshed[f.TShape().get()] = quads_on(out.mesh, out.target_surface, ids.id(EntityKind::Surface, f), up);
  };
  if (plan.sources.size() == 1 && plan.targets.size() == 1 && rows.empty() && !target_has_more) {
    const TopoDS_Face &source = plan.sources[0], &target = plan.targets[0];
    if (const auto it = meshed.find(source.TShape().get()); it != meshed.end())
      out.mesh = reused_mesh(it->second, source, gp_Vec(0, 0, 0));
    else if (const auto at = meshed.find(target.TShape().get()); at != meshed.end() && plan.curved_target)
      out.mesh = reused_mesh(carried_back(at->second, plan.direction, level(source, plan.direction)), source, gp_Vec(0, 0, 0));
    else if (at != meshed.end() && (plan.tapered || plan.axis))
      throw ModelError("volume " + std::to_string(plan.verdict.volume_id) + ": a tapered or turning sweep to " +
                       surface_name(ids, target) + " cannot take that surface's mesh from a volume meshed before");
    else if (at != meshed.end())
      out.mesh = reused_mesh(at->second, source, -up);
    else
      out.mesh = planar_face_mesh(source, intervals, name, normal, rings, plan.tapered);
    orient_planar_quads(out.mesh.nodes, out.mesh.quads, normal);
    out.source_surface.assign(out.mesh.quads.size(), ids.id(EntityKind::Surface, source));
    out.target_surface.assign(out.mesh.quads.size(), ids.id(EntityKind::Surface, target));
    remember();
    return out;
  }
  // The pieces: the source faces as they are towards one curved target, else split along the
  // target faces' outlines moved down onto them (along the sweep onto the source's plane, for a
  // curved end of several faces: their common curves).
  std::vector<TopoDS_Face> pieces;
  std::map<const TopoDS_TShape*, TopoDS_Edge> original;  // split part -> the solid's edge
  Intervals piece_intervals = intervals;
  if (plan.curved_target && plan.targets.size() == 1) {
    pieces = plan.sources;
  } else {
    gp_Trsf down;
    down.SetTranslation(-up);
    TopTools_ListOfShape objects, tools;
    for (const auto& f : plan.sources) objects.Append(f);
    std::vector<BRepBuilderAPI_Transform> moved;  // each target moved down, kept to find its edges
    std::vector<std::pair<TopoDS_Edge, TopoDS_Edge>> projected;  // (curve on the source's plane, the end's curve)
    if (plan.curved_target || plan.tapered) {
      const gp_Pln plane = BRepAdaptor_Surface(plan.sources[0]).Plane();
      for (const auto& edge : common_curves(plan.targets)) {
        double first = 0, last = 0;
        const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, first, last);
        if (curve.IsNull()) continue;
        const Handle(Geom_Curve) flat = GeomProjLib::ProjectOnPlane(new Geom_TrimmedCurve(curve, first, last), new Geom_Plane(plane), plan.direction, true);
        BRepBuilderAPI_MakeEdge make(flat, first, last);
        if (!make.IsDone())
          throw ModelError(name + ": cannot carry a curve of the curved end along the sweep onto the source's plane");
        projected.emplace_back(make.Edge(), edge);
        tools.Append(make.Edge());
      }
    } else {
      for (const auto& f : plan.targets) tools.Append(moved.emplace_back(f, down, true).Shape());
    }
    for (const auto& row : rows) tools.Append(row);
    BRepAlgoAPI_Splitter splitter;
    splitter.SetArguments(objects);
    splitter.SetTools(tools);
    splitter.Build();
    if (!splitter.IsDone()) throw ModelError(name + ": cannot split the source faces along the targets' outlines");
    for (const auto& f : plan.sources)
      for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next())
        for (const auto& part : splitter.Modified(ex.Current())) original[part.TShape().get()] = TopoDS::Edge(ex.Current());
    for (TopExp_Explorer ex(splitter.Shape(), TopAbs_FACE); ex.More(); ex.Next()) pieces.push_back(TopoDS::Face(ex.Current()));
    // The pieces' curves keep the model's counts: a source edge's parts share its intervals, and
    // a target's outline moved down keeps the target edge's (then the source's, where both lie).
    auto keep_counts = [&](const TopoDS_Shape& edge, int total) {
      std::vector<TopoDS_Edge> parts;
      for (const auto& part : splitter.Modified(edge)) parts.push_back(TopoDS::Edge(part));
      if (parts.empty()) parts.push_back(TopoDS::Edge(edge));
      spread_intervals(piece_intervals, parts, total);
    };
    for (std::size_t t = 0; t < moved.size(); ++t)
      for (TopExp_Explorer ex(plan.targets[t], TopAbs_EDGE); ex.More(); ex.Next())
        keep_counts(moved[t].ModifiedShape(ex.Current()), intervals.of(TopoDS::Edge(ex.Current())));
    for (const auto& [flat, edge] : projected) keep_counts(flat, intervals.of(edge));
    for (const auto& f : plan.sources)
      for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) keep_counts(ex.Current(), intervals.of(TopoDS::Edge(ex.Current())));
    // And placed nodes (Intervals::nodes): each part of a source edge, or of a target's edge
    // moved down, has those on it. Where the nodes split at the parts' ends, each part takes as
    // many intervals as it has of them, not its share by length (a source edge whose nodes were
    // carried from a target's split edge, uneven: cracked along the linking face above it).
    // (An edge the split leaves whole has them all, as they are; the parts of one, those within
    // the merging distance: nodes carried up to the STEP rod's imprecise top circle stop 4.4e-5
    // short of its vertex, within its tolerance, and taken as off the curve, the sweep beside
    // laid its own even nodes on it: 4 nonconformal surfaces, 320 open edges.)
    auto keep_nodes = [&](const TopoDS_Shape& edge, const std::vector<gp_Pnt>& placed) {
      std::vector<TopoDS_Edge> parts;
      for (const auto& part : splitter.Modified(edge)) parts.push_back(TopoDS::Edge(part));
      const bool whole = parts.empty();
      if (whole) parts.push_back(TopoDS::Edge(edge));
      std::vector<std::vector<gp_Pnt>> on;
      std::size_t segments = 0;
      for (const auto& part : parts) {
        on.push_back(whole ? placed : points_along(part, placed, merging));
        segments += on.back().empty() ? placed.size() : on.back().size() - 1;
      }
      const bool split_at_parts = segments + 1 == placed.size();
      for (std::size_t i = 0; i < parts.size(); ++i) {
        if (split_at_parts) piece_intervals.set(parts[i], int(on[i].size()) - 1);
        if (int(on[i].size()) == piece_intervals.of(parts[i]) + 1) piece_intervals.place(parts[i], std::move(on[i]));
      }
    };
    for (const auto& f : plan.sources)
      for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next())
        if (const auto* placed = intervals.nodes(TopoDS::Edge(ex.Current()))) keep_nodes(ex.Current(), *placed);
    for (std::size_t t = 0; t < moved.size(); ++t)
      for (TopExp_Explorer ex(plan.targets[t], TopAbs_EDGE); ex.More(); ex.Next())
        if (const auto* placed = intervals.nodes(TopoDS::Edge(ex.Current()))) {
          std::vector<gp_Pnt> below;
          for (const auto& p : *placed) below.push_back(p.Translated(-up));
          keep_nodes(moved[t].ModifiedShape(ex.Current()), below);
        }
  }
  NodeMerger merger(merging, tolerance);
  auto surface_at = [&](const std::vector<TopoDS_Face>& faces, const gp_Pnt& p) {
    for (const auto& f : faces)
      if (BRepClass_FaceClassifier(f, p, tolerance).State() != TopAbs_OUT) return ids.id(EntityKind::Surface, f);
    return 0;
  };
  // The surfaces a piece lies on and under, from a point inside it.
  auto source_of = [&](const gp_Pnt& p) { return surface_at(plan.sources, p); };
  // (A tapered sweep's target is narrower than its source where it tapers: a point of a piece
  // there, moved up, may miss it; then the target nearest to it.)
  auto target_of = [&](const gp_Pnt& p) {
    if (plan.curved_target) return first_along(plan.targets, p, plan.direction, tolerance, ids);
    const int on = surface_at(plan.targets, p.Translated(up));
    if (on != 0 || !plan.tapered) return on;
    int nearest = 0;
    double best = 1e300;
    for (const auto& f : plan.targets) {
      BRepExtrema_DistShapeShape gap(BRepBuilderAPI_MakeVertex(p.Translated(up)).Vertex(), f);
      if (gap.IsDone() && gap.Value() < best) best = gap.Value(), nearest = ids.id(EntityKind::Surface, f);
    }
    return nearest;
  };
  // An end face a volume meshed before keeps its mesh where it is one piece, not cut by the
  // other ends' outlines (a neighbour's mesh across a cut lies on it whole): that piece takes
  // it, moved onto the source's plane, and the pieces beside it must meet its nodes (checked
  // below). A face cut into several pieces can only where its mesh follows the cuts.
  std::map<std::size_t, QuadMesh> premeshed;  // by piece
  {
    std::vector<int> piece_source(pieces.size(), 0), piece_target(pieces.size(), 0);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      gp_Pnt inside;
      if (!point_inside_face(pieces[i], inside)) continue;
      piece_source[i] = source_of(inside), piece_target[i] = target_of(inside);
    }
    auto take = [&](const TopoDS_Face& f, const std::vector<int>& piece_of, auto&& moved) {
      const auto it = meshed.find(f.TShape().get());
      if (it == meshed.end()) return;
      const int id = ids.id(EntityKind::Surface, f);
      std::vector<std::size_t> cut;  // the pieces of f
      for (std::size_t i = 0; i < pieces.size(); ++i)
        if (piece_of[i] == id) cut.push_back(i);
      if (cut.size() == 1) {
        if (!premeshed.count(cut[0])) premeshed[cut[0]] = reused_mesh(moved(it->second), pieces[cut[0]], gp_Vec(0, 0, 0));
        return;
      }
      std::vector<TopoDS_Face> faces;
      for (std::size_t i : cut) faces.push_back(pieces[i]);
      const auto parts = cut.empty() ? std::vector<QuadMesh>{} : parted_mesh(moved(it->second), faces, 10 * tolerance);
      if (parts.empty())
        throw ModelError("volume " + std::to_string(plan.verdict.volume_id) + ": a sweep from several faces or to several cannot take " +
                         surface_name(ids, f) + "'s mesh from a volume meshed before: the other ends' outlines cut it in " +
                         std::to_string(cut.size()) + " pieces, across its quads");
      for (std::size_t k = 0; k < cut.size(); ++k)
        if (!premeshed.count(cut[k])) premeshed[cut[k]] = reused_mesh(parts[k], pieces[cut[k]], gp_Vec(0, 0, 0));
    };
    const double base = level(plan.sources[0], plan.direction);
    for (const auto& f : plan.sources) take(f, piece_source, [](const QuadMesh& m) { return m; });
    for (const auto& f : plan.targets)
      if (plan.tapered && meshed.count(f.TShape().get()))
        throw ModelError("volume " + std::to_string(plan.verdict.volume_id) + ": a tapered sweep to " + surface_name(ids, f) +
                         " cannot take that surface's mesh from a volume meshed before");
    for (const auto& f : plan.targets)
      take(f, piece_target, [&](const QuadMesh& m) {
        if (plan.curved_target) return carried_back(m, plan.direction, base);
        QuadMesh down = m;
        for (auto& p : down.nodes) p = {p[0] - up.X(), p[1] - up.Y(), p[2] - up.Z()};
        return down;
      });
  }
  const std::size_t taken = premeshed.size();
  // A ring spaces its hole's nodes as its outline's: where the hole is another piece's outline
  // (the shared bolt's shank on its head, the head swept from the disc and the ring round it),
  // that piece's nodes on it differ, and the volume would crack there. So a piece gets no ring
  // when one of its hole's curves bounds another piece too.
  std::map<const TopoDS_TShape*, int> pieces_on;  // edge -> how many pieces it bounds
  for (const auto& f : pieces) {
    TopTools_IndexedMapOfShape edges;
    TopExp::MapShapes(f, TopAbs_EDGE, edges);
    for (int i = 1; i <= edges.Extent(); ++i) ++pieces_on[edges(i).TShape().get()];
  }
  auto hole_edges = [](const TopoDS_Face& face) {
    const TopoDS_Wire outer = BRepTools::OuterWire(face);
    TopTools_IndexedMapOfShape edges;
    for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next())
      if (!w.Current().IsSame(outer)) TopExp::MapShapes(w.Current(), TopAbs_EDGE, edges);
    return edges;
  };
  auto hole_bounds_another_piece = [&](const TopoDS_Face& face) {
    const auto edges = hole_edges(face);
    for (int e = 1; e <= edges.Extent(); ++e)
      if (pieces_on[edges(e).TShape().get()] > 1) return true;
    return false;
  };
  // Unless the piece inside the ring takes the ring's hole nodes: a piece bounded by one wire,
  // all of it the ring's hole, gets the circle scheme on them (the bolt's head: the shank's end
  // inside the ring round it), and a piece whose outline is the ring's hole and that has a hole
  // of its own, a ring on them (the pump nut's end: the fillet's shadow round the bore, inside
  // the ring under the flat end), and the two are meshed together.
  // (A ring inside only under an end square to the sweep: dropped onto i02o_m2's pocket floor at
  // 45 degrees, the two rings' rows gave hexes of 0.119 where Gmsh's quads give 0.377.)
  auto under_square_end = [&](std::size_t i) {
    gp_Pnt inside;
    if (!point_inside_face(pieces[i], inside)) return false;
    const int id = target_of(inside);
    for (const auto& f : plan.targets)
      if (ids.id(EntityKind::Surface, f) == id) {
        const auto n = planar_outward_normal(f);
        return n && std::abs(n->Dot(plan.direction)) > 1 - 1e-9;
      }
    return false;
  };
  for (std::size_t i = 0; i < pieces.size() && rings; ++i) {
    if (premeshed.count(i) || !hole_bounds_another_piece(pieces[i])) continue;
    auto ring = ring_face_mesh(pieces[i], piece_intervals);
    if (!ring) continue;
    const auto ring_hole = hole_edges(pieces[i]);
    std::map<int, std::pair<int, TopoDS_Edge>> next;  // the ring's hole, node to node
    for (const auto& seg : ring->boundary)
      if (ring_hole.Contains(seg.edge)) next[seg.a] = {seg.b, seg.edge};
    for (std::size_t j = 0; j < pieces.size() && !next.empty(); ++j) {
      if (j == i || premeshed.count(j)) continue;
      TopTools_IndexedMapOfShape wires, edges;
      TopExp::MapShapes(pieces[j], TopAbs_WIRE, wires);
      TopExp::MapShapes(pieces[j], TopAbs_EDGE, edges);
      // Inside: all of j's edges are the ring's hole; a ring inside: the ring's hole is one of
      // j's two wires (so j's other edges are its own hole's).
      bool inside = wires.Extent() == 1 && edges.Extent() == ring_hole.Extent();
      for (int e = 1; e <= edges.Extent() && inside; ++e) inside = ring_hole.Contains(edges(e));
      bool ring_inside = false;
      for (int w = 1; w <= wires.Extent() && wires.Extent() == 2 && !inside && !ring_inside && under_square_end(i); ++w) {
        TopTools_IndexedMapOfShape wire_edges;
        TopExp::MapShapes(wires(w), TopAbs_EDGE, wire_edges);
        ring_inside = wire_edges.Extent() == ring_hole.Extent();
        for (int e = 1; e <= wire_edges.Extent() && ring_inside; ++e) ring_inside = ring_hole.Contains(wire_edges(e));
      }
      if (!inside && !ring_inside) continue;
      WireNodes hole;
      int at = next.begin()->first;
      for (std::size_t k = 0; k < next.size(); ++k) {
        const auto it = next.find(at);
        if (it == next.end()) break;
        hole.points.emplace_back(ring->nodes[at][0], ring->nodes[at][1], ring->nodes[at][2]);
        hole.edges.push_back(it->second.second);
        at = it->second.first;
      }
      if (hole.points.size() != next.size() || at != next.begin()->first) break;  // not one loop
      auto within = inside ? disk_face_mesh(pieces[j], intervals.size(), hole) : ring_face_mesh(pieces[j], piece_intervals, &hole);
      if (!within) break;
      premeshed[i] = smoothed_planar(std::move(*ring), normal);
      premeshed[j] = inside ? std::move(*within) : smoothed_planar(std::move(*within), normal);
      break;
    }
  }
  std::map<std::pair<int, int>, int> between_pieces;  // a segment of a curve two pieces share -> pieces with it
  for (std::size_t piece = 0; piece < pieces.size(); ++piece) {
    const TopoDS_Face& face = pieces[piece];
    const auto ready = premeshed.find(piece);
    const QuadMesh m = ready != premeshed.end()
                           ? ready->second
                           : planar_face_mesh(face, piece_intervals, name + " (piece " + std::to_string(piece + 1) + ")", normal,
                                              rings && !hole_bounds_another_piece(face));
    // Only a piece's boundary nodes can be another piece's.
    std::vector<int> id(m.nodes.size(), -1);
    for (const auto& seg : m.boundary)
      for (int n : {seg.a, seg.b})
        if (id[n] < 0) id[n] = merger.add(m.nodes[n], out.mesh.nodes);
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      if (id[i] < 0) id[i] = int(out.mesh.nodes.size()), out.mesh.nodes.push_back(m.nodes[i]);
    // Which surfaces the piece belongs to, from a point inside it: its first quad's centre.
    const auto& q0 = m.quads.at(0);
    gp_XYZ centre(0, 0, 0);
    for (int k : q0) centre += gp_XYZ(m.nodes[k][0], m.nodes[k][1], m.nodes[k][2]) / 4;
    const int source = source_of(gp_Pnt(centre));
    const int target = target_of(gp_Pnt(centre));
    for (const auto& q : m.quads) {
      out.mesh.quads.push_back({id[q[0]], id[q[1]], id[q[2]], id[q[3]]});
      out.source_surface.push_back(source), out.target_surface.push_back(target);
    }
    for (const auto& seg : m.boundary) {
      const auto it = original.find(seg.edge.TShape().get());
      out.mesh.boundary.push_back({id[seg.a], id[seg.b], it == original.end() ? seg.edge : it->second});
      if (pieces_on[seg.edge.TShape().get()] > 1) ++between_pieces[std::minmax(id[seg.a], id[seg.b])];
    }
  }
  if (taken > 0)
    for (const auto& [ends, count] : between_pieces)
      if (count != 2)
        throw ModelError("volume " + std::to_string(plan.verdict.volume_id) + ": " + name +
                         ": the mesh an end face took from a volume meshed before does not meet the next piece's nodes");
  orient_planar_quads(out.mesh.nodes, out.mesh.quads, normal);
  remember();
  return out;
}

// A face on which the straight line between any two of its points lies: a plane. (On a cylinder
// or a cone only along a ruling, which a tapered sweep's nodes need not follow: a frustum cut
// beside its axis, its base's arc 161 degrees round, its top's 120.)
bool planar(const TopoDS_Face& face) { return BRepAdaptor_Surface(face).GetType() == GeomAbs_Plane; }

// Edges end to end from a vertex, for distances along them: a linking face's lower or upper
// edges in a tapered sweep (a circle split in two arcs is one loop of them).
class EdgeRun {
 public:
  // Empty unless `edges` join end to end from `start` (one of their vertices; a loop's any).
  static std::optional<EdgeRun> from(const std::vector<TopoDS_Edge>& edges, const TopoDS_Vertex& start, bool reversed = false) {
    EdgeRun run;
    std::vector<bool> used(edges.size(), false);
    TopoDS_Vertex at = start;
    for (std::size_t k = 0; k < edges.size(); ++k) {
      std::vector<std::size_t> next;
      for (std::size_t e = 0; e < edges.size(); ++e)
        if (!used[e] && (TopExp::FirstVertex(edges[e]).IsSame(at) || TopExp::LastVertex(edges[e]).IsSame(at))) next.push_back(e);
      if (next.empty()) return std::nullopt;
      const std::size_t e = reversed && k == 0 && next.size() > 1 ? next[1] : next[0];
      used[e] = true;
      const bool forward = TopExp::FirstVertex(edges[e]).IsSame(at);
      run.legs_.push_back({edges[e], forward, GCPnts_AbscissaPoint::Length(BRepAdaptor_Curve(edges[e]))});
      run.total_ += run.legs_.back().length;
      at = forward ? TopExp::LastVertex(edges[e]) : TopExp::FirstVertex(edges[e]);
      if (edges.size() == 1 && reversed) run.legs_.back().forward = !forward;  // a closed edge the other way round
    }
    return run;
  }
  // How far along the run p's foot on it lies, 0 to 1.
  double share_of(const gp_Pnt& p) const {
    double best = 1e300, share = 0, before = 0;
    for (const auto& leg : legs_) {
      const BRepAdaptor_Curve c(leg.edge);
      if (const auto [u, gap] = foot_on_edge(c, p); gap < best) {
        const double along = GCPnts_AbscissaPoint::Length(c, c.FirstParameter(), u);
        best = gap, share = (before + (leg.forward ? along : leg.length - along)) / total_;
      }
      before += leg.length;
    }
    return share;
  }
  gp_Pnt at(double share) const {
    double left = std::clamp(share, 0.0, 1.0) * total_;
    for (std::size_t k = 0; k < legs_.size(); ++k) {
      const auto& leg = legs_[k];
      if (left > leg.length && k + 1 < legs_.size()) {
        left -= leg.length;
        continue;
      }
      const BRepAdaptor_Curve c(leg.edge);
      const double along = leg.forward ? left : leg.length - left;
      return c.Value(GCPnts_AbscissaPoint(c, along, c.FirstParameter()).Parameter());
    }
    return gp_Pnt();
  }
  bool closed() const { return !legs_.empty() && start_vertex().IsSame(end_vertex()); }
  TopoDS_Vertex start_vertex() const {
    return legs_.front().forward ? TopExp::FirstVertex(legs_.front().edge) : TopExp::LastVertex(legs_.front().edge);
  }
  TopoDS_Vertex end_vertex() const {
    return legs_.back().forward ? TopExp::LastVertex(legs_.back().edge) : TopExp::FirstVertex(legs_.back().edge);
  }

 private:
  struct Leg {
    TopoDS_Edge edge;
    bool forward;
    double length;
  };
  std::vector<Leg> legs_;
  double total_ = 0;
};

// Where a node of the source's boundary goes in a tapered sweep, across a linking face: from its
// lower edges (on the source, or atop the face under it) to the same share of the length along
// the face's upper edges as it lies along the lower, from the end the face's side edge joins
// (round a loop, from where one joins it, the way round whose quarter point lies nearer).
struct Crossing {
  EdgeRun below, above;
  gp_Pnt operator()(const gp_Pnt& p) const { return above.at(below.share_of(p)); }
};

Crossing crossing(const std::vector<TopoDS_Edge>& lower, const TopoDS_Face& linking, const std::vector<TopoDS_Edge>& upper) {
  TopTools_IndexedMapOfShape low, high, ends;
  for (const auto& e : lower) TopExp::MapShapes(e, TopAbs_VERTEX, low), ends.Add(e);
  for (const auto& e : upper) TopExp::MapShapes(e, TopAbs_VERTEX, high), ends.Add(e);
  // The vertex each side edge (or seam) joins on the lower edges, and on the upper.
  std::vector<std::pair<TopoDS_Vertex, TopoDS_Vertex>> joined;
  for (TopExp_Explorer ex(linking, TopAbs_EDGE); ex.More(); ex.Next()) {
    if (ends.Contains(ex.Current())) continue;
    const TopoDS_Vertex a = TopExp::FirstVertex(TopoDS::Edge(ex.Current())), b = TopExp::LastVertex(TopoDS::Edge(ex.Current()));
    if (low.Contains(a) && high.Contains(b)) joined.emplace_back(a, b);
    if (low.Contains(b) && high.Contains(a)) joined.emplace_back(b, a);
  }
  // The lower run from an end of it (a loop: from a joined vertex), the upper from its partner.
  TopoDS_Vertex from = TopoDS::Vertex(low(1)), to;
  for (int v = 1; v <= low.Extent(); ++v) {
    int uses = 0;
    for (const auto& e : lower) uses += int(TopExp::FirstVertex(e).IsSame(low(v))) + int(TopExp::LastVertex(e).IsSame(low(v)));
    const bool joins = std::any_of(joined.begin(), joined.end(), [&](const auto& j) { return j.first.IsSame(low(v)); });
    if (uses == 1 && joins) {
      from = TopoDS::Vertex(low(v));
      break;
    }
    if (joins) from = TopoDS::Vertex(low(v));
  }
  for (const auto& [a, b] : joined)
    if (a.IsSame(from)) to = b;
  if (to.IsNull()) {  // nothing joins them: the upper vertex nearest
    double best = 1e300;
    for (int v = 1; v <= high.Extent(); ++v)
      if (const double gap = BRep_Tool::Pnt(TopoDS::Vertex(high(v))).Distance(BRep_Tool::Pnt(from)); gap < best)
        best = gap, to = TopoDS::Vertex(high(v));
  }
  const auto below = EdgeRun::from(lower, from);
  auto above = EdgeRun::from(upper, to);
  if (!below || !above) throw ModelError("a tapered sweep's linking face has edges at one level that do not join end to end");
  if (below->closed()) {
    const auto other = EdgeRun::from(upper, to, true);
    if (other && below->at(0.25).Distance(other->at(0.25)) < below->at(0.25).Distance(above->at(0.25))) above = other;
  }
  return {*below, *above};
}

// Where a sweep's inner nodes (`nodes` not `placed`) go, into `moved`, when its boundary nodes go
// from `from` to `to`: by the boundary's least-squares affine map (Knupp), plus what the map
// misses at the boundary (a tube whose inner wall stands while its outer one draws in) spread
// inwards by the inverse fourth power of distance (after Roca and Sarrate's correction; the
// drawn-in tube: mean 0.866, 0.864 by the square; none: inverted). `weights`: each inner node's
// summed weights.
void carry_inwards(const std::vector<MeshPoint>& nodes, const std::vector<bool>& placed, const std::vector<MeshPoint>& from,
                   const std::vector<MeshPoint>& to, std::vector<MeshPoint>& moved, std::vector<double>& weights, int volume_id) {
  const auto map = AffineMap::fit(from, to);
  if (!map) throw ModelError("volume " + std::to_string(volume_id) + ": the source's boundary is on one line");
  std::vector<MeshPoint> missed(from.size());
  for (std::size_t b = 0; b < from.size(); ++b) {
    const MeshPoint fit = (*map)(from[b]);
    for (int c = 0; c < 3; ++c) missed[b][c] = to[b][c] - fit[c];
  }
  weights.assign(nodes.size(), 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (placed[i]) continue;
    const auto& x = nodes[i];
    MeshPoint correction{0, 0, 0};
    for (std::size_t b = 0; b < from.size(); ++b) {
      const double d2 = (x[0] - from[b][0]) * (x[0] - from[b][0]) + (x[1] - from[b][1]) * (x[1] - from[b][1]) +
                        (x[2] - from[b][2]) * (x[2] - from[b][2]);
      const double w = 1 / std::max(d2 * d2, 1e-300);
      weights[i] += w;
      for (int c = 0; c < 3; ++c) correction[c] += w * missed[b][c];
    }
    moved[i] = (*map)(x);
    for (int c = 0; c < 3; ++c) moved[i][c] += correction[c] / weights[i];
  }
}

// Each source node carried along `d` onto the curved target (the first point where its line
// meets one of its faces, or a face's surface just past its outline, where a boundary node's line runs
// along a linking face into the target's edge). Returns the longest way any went; throws when a
// line misses the target or meets it at the source. `ways`: how far each node went.
double drop_onto(const std::vector<TopoDS_Face>& targets, const gp_Dir& d, const std::vector<MeshPoint>& from,
                 std::vector<MeshPoint>& onto, std::vector<double>& ways, double tolerance, int volume_id) {
  FirstHits first_hit(targets, tolerance);
  std::vector<std::pair<TopoDS_Edge, Bnd_Box>> target_edges;
  for (const auto& f : targets)
    for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {
      if (BRep_Tool::Degenerated(TopoDS::Edge(ex.Current()))) continue;
      Bnd_Box box;
      BRepBndLib::Add(ex.Current(), box);
      box.Enlarge(10 * tolerance);
      target_edges.emplace_back(TopoDS::Edge(ex.Current()), box);
    }
  double longest = 0;
  onto.resize(from.size());
  ways.resize(from.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    const gp_Pnt p(from[i][0], from[i][1], from[i][2]);
    double way = first_hit(p, d).second;
    if (way < 0) {
      // A line that runs into a target's edge and only touches its face there (a bore's edge
      // along the bore into the fillet round its mouth) meets it at the edge; failing that, the
      // nearest point on any target's surface, past its outline.
      const Handle(Geom_Line) line = new Geom_Line(p, d);
      for (const auto& [edge, box] : target_edges) {
        if (box.IsOut(gp_Lin(p, d))) continue;
        double first = 0, last = 0;
        const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, first, last);
        if (curve.IsNull()) continue;
        GeomAPI_ExtremaCurveCurve closest(line, curve, -Precision::Infinite(), Precision::Infinite(), first, last);
        for (int k = 1; k <= closest.NbExtrema(); ++k) {
          if (closest.Distance(k) > 10 * tolerance) continue;
          gp_Pnt on_line, on_edge;
          closest.Points(k, on_line, on_edge);
          const double w = gp_Vec(p, on_line).Dot(gp_Vec(d));
          if (w > -tolerance && (way < 0 || w < way)) way = w;
        }
      }
    }
    if (way < 0) {
      for (std::size_t t = 0; t < targets.size(); ++t) {
        GeomAPI_IntCS on_surface(new Geom_Line(p, d), BRep_Tool::Surface(targets[t]));
        for (int k = 1; on_surface.IsDone() && k <= on_surface.NbPoints(); ++k) {
          const double w = gp_Vec(p, on_surface.Point(k)).Dot(gp_Vec(d));
          if (w > -tolerance && (way < 0 || w < way)) way = w;
        }
      }
    }
    if (way <= 10 * tolerance)
      throw ModelError("volume " + std::to_string(volume_id) + ": the line along the sweep from (" + std::to_string(p.X()) +
                       ", " + std::to_string(p.Y()) + ", " + std::to_string(p.Z()) + ") " +
                       (way < 0 ? "misses the curved target" : "meets the curved target at the source"));
    const gp_Pnt q = p.Translated(gp_Vec(d) * way);
    onto[i] = {q.X(), q.Y(), q.Z()};
    ways[i] = way;
    longest = std::max(longest, way);
  }
  return longest;
}

// A sweep's end when it is one plane (one face or several) slanted to the sweep: where the
// source's nodes are dropped along it.
std::optional<DropOntoPlane> slanted_plane_end(const SweepPlan& plan) {
  if (!plan.curved_target || plan.axis || plan.tapered || plan.targets.empty()) return std::nullopt;
  std::optional<gp_Pln> plane;
  for (const auto& f : plan.targets) {
    const BRepAdaptor_Surface s(f, false);
    if (s.GetType() != GeomAbs_Plane) return std::nullopt;
    const gp_Pln p = s.Plane();
    if (!plane) plane = p;
    else if (!p.Axis().IsParallel(plane->Axis(), 1e-9) || plane->Distance(p.Location()) > 1e-7 * (1 + p.Location().XYZ().Modulus()))
      return std::nullopt;
  }
  const gp_Dir n = plane->Axis().Direction();
  if (std::abs(n.Dot(plan.direction)) > 1 - 1e-9) return std::nullopt;
  return DropOntoPlane{{plan.direction.X(), plan.direction.Y(), plan.direction.Z()}, {n.X(), n.Y(), n.Z()}, n.XYZ().Dot(plane->Location().XYZ())};
}

// The shares of the way (0 to 1, `layers` steps) of the nodes of `mesh`, a face's mesh (`next_to`:
// its edge_neighbours), up the column of its edges that rises from `from` along `d` over
// `height`; nothing when no node of it is at `from`, or its edges there do not rise `layers`
// steps to the far end.
std::optional<std::vector<double>> rising_column(const QuadMesh& mesh, const std::vector<std::vector<int>>& next_to,
                                                 const MeshPoint& from, const gp_Dir& d, int layers, double height,
                                                 double tolerance) {
  auto distance = [](const MeshPoint& a, const MeshPoint& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); };
  int at = -1;
  for (int i = 0; i < int(mesh.nodes.size()); ++i)
    if (distance(mesh.nodes[i], from) <= tolerance) at = i;
  if (at < 0) return std::nullopt;
  auto rise = [&](int a, int b) {
    const auto &p = mesh.nodes[a], &q = mesh.nodes[b];
    return ((q[0] - p[0]) * d.X() + (q[1] - p[1]) * d.Y() + (q[2] - p[2]) * d.Z()) / std::max(distance(p, q), 1e-300);
  };
  std::vector<double> shares{0.0};
  for (int k = 0; k < layers; ++k) {
    int up = -1;
    for (int j : next_to[at])
      if (rise(at, j) > 0.7 && (up < 0 || rise(at, j) > rise(at, up))) up = j;
    if (up < 0) return std::nullopt;
    at = up;
    const auto& q = mesh.nodes[at];
    shares.push_back(((q[0] - from[0]) * d.X() + (q[1] - from[1]) * d.Y() + (q[2] - from[2]) * d.Z()) / height);
  }
  if (std::abs(shares.back() - 1) * std::abs(height) > tolerance) return std::nullopt;
  return shares;
}

// The quads turned to go round `d` anticlockwise, as a hex's bottom face goes round towards its top.
std::vector<std::array<int, 4>> turned_along(std::vector<std::array<int, 4>> quads, const std::vector<MeshPoint>& nodes, const gp_Vec& d) {
  for (auto& q : quads) {
    const auto &a = nodes[q[0]], &b = nodes[q[1]], &c = nodes[q[2]], &e = nodes[q[3]];
    const gp_Vec ac(c[0] - a[0], c[1] - a[1], c[2] - a[2]), be(e[0] - b[0], e[1] - b[1], e[2] - b[2]);
    if (ac.Crossed(be).Dot(d) < 0) std::swap(q[1], q[3]);
  }
  return quads;
}

// The point of `e` at `level` along `d` (its levels rising or falling along it).
gp_Pnt point_at_level(const TopoDS_Edge& e, const gp_Dir& d, double level) {
  const BRepAdaptor_Curve c(e);
  double a = c.FirstParameter(), b = c.LastParameter();
  const bool rising = c.Value(b).XYZ().Dot(d.XYZ()) > c.Value(a).XYZ().Dot(d.XYZ());
  for (int step = 0; step < 60; ++step) {
    const double m = (a + b) / 2;
    ((c.Value(m).XYZ().Dot(d.XYZ()) < level) == rising ? a : b) = m;
  }
  return c.Value((a + b) / 2);
}

// The worst scaled Jacobian of the hexes from each quad of `source` straight to its image in
// `top` (one layer: the sweep's layers between are shares of it).
double worst_column(const QuadMesh& source, const std::vector<MeshPoint>& top, const gp_Vec& d) {
  double worst = 1;
  for (const auto& q : turned_along(source.quads, source.nodes, d)) {
    std::array<MeshPoint, 8> corners;
    for (int k = 0; k < 4; ++k) corners[k] = source.nodes[q[k]], corners[k + 4] = top[q[k]];
    worst = std::min(worst, hex_scaled_jacobian(corners));
  }
  return worst;
}

// Each free node's move from `mesh` to `moved` replaced by the mean of its edge neighbours',
// `passes` times over (Gauss-Seidel): a tangle where the moves change abruptly is spread out.
void even_out_moves(const QuadMesh& mesh, const std::vector<bool>& fixed, std::vector<MeshPoint>& moved, int passes) {
  const std::size_t n = mesh.nodes.size();
  const auto next_to = edge_neighbours(n, mesh.quads);
  std::vector<MeshPoint> move(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) move[i][c] = moved[i][c] - mesh.nodes[i][c];
  for (int pass = 0; pass < passes; ++pass)
    for (std::size_t i = 0; i < n; ++i) {
      if (fixed[i] || next_to[i].empty()) continue;
      MeshPoint mean{0, 0, 0};
      for (int j : next_to[i])
        for (int c = 0; c < 3; ++c) mean[c] += move[j][c] / double(next_to[i].size());
      move[i] = mean;
    }
  for (std::size_t i = 0; i < n; ++i)
    if (!fixed[i])
      for (int c = 0; c < 3; ++c) moved[i][c] = mesh.nodes[i][c] + move[i][c];
}

VolumeMesh sweep_volume(const SweepPlan& plan, const TopoDS_Shape& solid, const EntityIds& ids, const Intervals& intervals,
                        const std::unordered_set<const TopoDS_TShape*>& shared_edges,
                        NodeMerger& merger, std::vector<MeshPoint>& nodes, EndMeshes& meshed, EndMeshes& side_meshes,
                        double& surface_seconds, bool rings) {
  const auto start = std::chrono::steady_clock::now();
  // An end that a volume meshed before has as its side carries that volume's quads: a straight
  // sweep takes them as it takes a neighbour's end.
  if (!plan.tapered && !plan.axis)
    for (const auto* ends : {&plan.sources, &plan.targets})
      for (const auto& f : *ends)
        if (const auto it = side_meshes.find(f.TShape().get()); it != side_meshes.end()) meshed.try_emplace(f.TShape().get(), it->second);
  auto none_meshed = [&](const std::vector<TopoDS_Face>& faces) {
    return std::none_of(faces.begin(), faces.end(), [&](const TopoDS_Face& f) { return meshed.count(f.TShape().get()); });
  };
  const bool ends_fresh = none_meshed(plan.sources) && none_meshed(plan.targets);
  SourceMesh end = source_mesh(plan, solid, ids, intervals, merger.merging(), merger.tolerance(), meshed, rings);
  const QuadMesh& source = end.mesh;
  const auto fixed = boundary_nodes(source);
  // Onto a slanted plane, the hexes' corners at that end are the dropped quads' times the slant's
  // cosine. Where one falls under 0.5 so, the source's quads are smoothed again for their images
  // there too (i02o_m2's bore onto the pocket's floor at 45 degrees: 0.377 -> 0.496), unless
  // the mesh is a neighbour's, whose hexes its inner nodes are. Not otherwise: it squares the
  // far end at the cost of the near one (the slanted rod: worst 0.728 -> 0.764, mean 0.948 ->
  // 0.943).
  const auto slant = ends_fresh ? slanted_plane_end(plan) : std::nullopt;
  auto dropped_worst = [&] {
    std::vector<MeshPoint> image = end.mesh.nodes;
    for (auto& p : image) p = dropped(*slant, p);
    const auto& [along, n, offset] = *slant;
    return std::abs(n[0] * along[0] + n[1] * along[1] + n[2] * along[2]) * planar_quad_quality(image, end.mesh.quads, n).min;
  };
  if (slant && dropped_worst() < 0.5) {
    const MeshPoint along{plan.direction.X(), plan.direction.Y(), plan.direction.Z()};
    smooth_planar_quads(end.mesh.nodes, end.mesh.quads, fixed, along, 15, &*slant);
    for (const auto& f : plan.sources)
      meshed[f.TShape().get()] = quads_on(end.mesh, end.source_surface, ids.id(EntityKind::Surface, f), gp_Vec(0, 0, 0));
  }
  surface_seconds += seconds_since(start);
  const gp_Vec d(plan.direction);
  const double h = plan.verdict.height;
  // Linking surface of each source edge: the solid's other face on that edge. One imprinted
  // across the sweep (by a neighbour that meets only part of the height) stops short of the
  // target: then each layer's side goes to the linking face it lies on.
  auto is_end = [&](const TopoDS_Shape& f) {
    auto same = [&](const TopoDS_Face& g) { return g.IsSame(f); };
    return std::any_of(plan.sources.begin(), plan.sources.end(), same) ||
           std::any_of(plan.targets.begin(), plan.targets.end(), same);
  };
  std::vector<TopoDS_Face> linking;
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next())
    if (!is_end(ex.Current())) linking.push_back(TopoDS::Face(ex.Current()));
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(solid, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  auto linking_face = [&](const TopoDS_Edge& e) {
    const int index = edge_faces.FindIndex(e);
    if (index > 0)
      for (const auto& f : edge_faces(index))
        if (!is_end(f)) return TopoDS::Face(f);
    return TopoDS_Face();
  };
  const std::size_t n = source.nodes.size();
  // Where each source node ends on the target: moved by the height; onto a curved target, along
  // the sweep to where it meets it, the layers as many as the longest way needs; in a tapered sweep, the
  // boundary's nodes across their linking faces and the others by the least-squares affine map
  // of the boundary's move (Knupp), each layer a share of the way; in a rotational one, turned
  // about the axis, each layer a share of the angle.
  std::vector<MeshPoint> top(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) top[i][c] = source.nodes[i][c] + h * d.Coord(c + 1);
  std::vector<double> ways;  // onto a curved target: how far each node goes
  const double longest = plan.curved_target ? drop_onto(plan.targets, plan.direction, source.nodes, top, ways,
                                                        merger.tolerance(), plan.verdict.volume_id)
                                            : std::abs(h);
  // As many layers as each side has intervals (the model's interval assignment made them
  // equal: a turning sweep's arcs, a side split by a neighbour's vertex); onto a curved target,
  // as many as the longest way needs, unless a side bounds a neighbour (below). Sides the
  // assignment could not match: a turn takes its shortest (the arc a core inside it shares), a
  // straight sweep its height's rule.
  int layers = edge_intervals(longest, intervals.size());
  std::vector<double> share;  // how far along the sweep each layer is, 0 to 1
  const auto chains = side_chains(solid, plan.sources, plan.targets);
  std::vector<int> sides;
  for (const auto& chain : chains) sides.push_back(intervals.of(chain));
  const bool even_sides = !sides.empty() && std::all_of(sides.begin(), sides.end(), [&](int n) { return n == sides[0]; });
  auto bounds_a_neighbour = [&](const EdgeChain& chain) {
    return std::any_of(chain.begin(), chain.end(), [&](const TopoDS_Edge& e) { return shared_edges.count(e.TShape().get()); });
  };
  // How far along a side chain its nodes are, 0 to 1, as its edges' intervals put them (evenly,
  // or where another sweep placed them: by their levels along this one).
  const double base = level(plan.sources[0], plan.direction);
  auto chain_shares = [&](const EdgeChain& chain) {
    double total = 0;
    std::vector<double> length;
    for (const auto& e : chain) total += length.emplace_back(GCPnts_AbscissaPoint::Length(BRepAdaptor_Curve(e)));
    std::vector<double> at{0.0};
    double before = 0;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const int m = intervals.of(chain[k]);
      std::vector<double> part;  // 0 to 1 along the edge, from its end nearer the source
      if (const auto* placed = intervals.nodes(chain[k])) {
        for (const auto& p : *placed) part.push_back(std::abs(p.XYZ().Dot(plan.direction.XYZ()) - base));
        std::sort(part.begin(), part.end());
        const double from = part.front(), span = std::max(part.back() - part.front(), 1e-300);
        for (auto& x : part) x = (x - from) / span;
      } else {
        for (int j = 0; j <= m; ++j) part.push_back(double(j) / m);
      }
      for (std::size_t j = 1; j < part.size(); ++j) at.push_back((before + length[k] * part[j]) / total);
      before += length[k];
    }
    return at;
  };
  // Each side's shares by the vertex it leaves the source from (its first edge's vertex that
  // lies on the source), for the nodes' own shares below.
  std::vector<std::pair<gp_Pnt, std::vector<double>>> side_shares;
  auto share_by_side = [&] {
    for (const auto& chain : chains) {
      const gp_Pnt pa = BRep_Tool::Pnt(TopExp::FirstVertex(chain[0])), pb = BRep_Tool::Pnt(TopExp::LastVertex(chain[0]));
      const bool a_on_source = std::abs(pa.XYZ().Dot(plan.direction.XYZ()) - base) <= std::abs(pb.XYZ().Dot(plan.direction.XYZ()) - base);
      side_shares.emplace_back(a_on_source ? pa : pb, chain_shares(chain));
    }
  };
  // Onto a curved end, a side that bounds a neighbour places the layers along each side as its
  // edges' intervals do, so that the neighbour's nodes up it meet them (i02o_m2's bore between
  // the strip's top end and the gusset's foot).
  if (plan.curved_target && even_sides && std::any_of(chains.begin(), chains.end(), bounds_a_neighbour)) {
    layers = sides[0];
    share_by_side();
  }
  if (!plan.curved_target) {
    if (even_sides)
      layers = sides[0];
    else if (!sides.empty() && plan.axis)
      layers = *std::min_element(sides.begin(), sides.end());
    // A side split by a neighbour's vertex (a low block beside this one, its top edge imprinted
    // on this one's side) places the layers: the neighbour's nodes up its part of the side are
    // where its own intervals put them, and this volume's layers must meet them. (A side split
    // only within this volume, where two of its faces meet, leaves the layers even: its other
    // sides' neighbours need them so.) Sides split differently (a slab between two others cut
    // at different places, swept across the cuts) each place their own nodes: each node then
    // takes its share from the sides', as onto a curved end.
    for (const auto& chain : chains) {
      const bool split = chain.size() > 1 || std::any_of(chain.begin(), chain.end(), [&](const TopoDS_Edge& e) { return intervals.nodes(e); });
      if (!split || plan.axis || intervals.of(chain) != layers || !bounds_a_neighbour(chain)) continue;
      share = chain_shares(chain);
      break;
    }
    if (!share.empty() && !plan.tapered && even_sides)
      for (const auto& chain : chains) {
        if (!bounds_a_neighbour(chain)) continue;
        const auto at = chain_shares(chain);
        bool same = true;
        for (std::size_t k = 0; k < at.size() && same; ++k) same = std::abs(at[k] - share[k]) < 1e-9;
        if (!same) {
          share_by_side();
          break;
        }
      }
  }
  if (share.empty())
    for (int k = 0; k <= layers; ++k) share.push_back(double(k) / layers);
  // A tapered sweep's boundary nodes, each up its stack of linking faces: where it crosses each
  // joint between them and where it reaches the target, with the face it crossed to get there.
  // A joint is a layer's level, so the nodes up the stack lie on it.
  std::vector<std::vector<std::pair<gp_Pnt, TopoDS_Face>>> climbs(n);
  bool stacked = false;
  if (plan.tapered) {
    const double tolerance = 1e3 * level_tolerance(solid);
    const TopoDS_Compound target = compound_of(plan.targets);
    TopTools_IndexedMapOfShape on_target;
    TopExp::MapShapes(target, TopAbs_EDGE, on_target);
    std::vector<double> joints;  // shares of the way, 0 to 1
    // Each linking face's edges at its two levels and the crossing between them, once.
    std::map<const TopoDS_TShape*, std::pair<LevelEdges, Crossing>> across;
    auto across_face = [&](const TopoDS_Face& f) -> const std::pair<LevelEdges, Crossing>& {
      if (const auto it = across.find(f.TShape().get()); it != across.end()) return it->second;
      const auto ends = lower_and_upper(f, plan.sources[0], target, plan.direction, tolerance);
      if (!ends)
        throw ModelError("volume " + std::to_string(plan.verdict.volume_id) + ": " + surface_name(ids, f) +
                         " does not stand between the ends of the sweep");
      return across.emplace(f.TShape().get(), std::make_pair(*ends, crossing(ends->first, f, ends->second))).first->second;
    };
    for (const auto& seg : source.boundary) {
      const TopoDS_Face face = linking_face(seg.edge);
      if (face.IsNull()) continue;
      for (int node : {seg.a, seg.b}) {
        if (!climbs[node].empty()) continue;
        gp_Pnt q(source.nodes[node][0], source.nodes[node][1], source.nodes[node][2]);
        TopoDS_Face f = face;
        for (std::size_t step = 0; step <= linking.size(); ++step) {
          const auto& [ends, cross] = across_face(f);
          q = cross(q);
          climbs[node].emplace_back(q, f);
          if (on_target.Contains(ends.second.front())) break;
          joints.push_back((q.XYZ().Dot(plan.direction.XYZ()) - base) / h);
          // The face over the upper edge q lies on.
          TopoDS_Face above;
          double nearest = 1e300;
          for (const auto& e : ends.second) {
            const double gap = foot_on_edge(BRepAdaptor_Curve(e), q).second;
            if (gap >= nearest) continue;
            for (const auto& g : edge_faces.FindFromKey(e))
              if (!g.IsSame(f) && !is_end(g)) above = TopoDS::Face(g), nearest = gap;
          }
          if (above.IsNull())
            throw ModelError("volume " + std::to_string(plan.verdict.volume_id) + ": no linking face stands on " + surface_name(ids, f));
          f = above;
        }
        stacked |= climbs[node].size() > 1;
      }
    }
    if (stacked) {
      // The layers between joints as many as the intervals of a side edge from the one to the
      // other, else as the size gives for the height between: as a neighbour sharing the face
      // above a joint has up it (a core in a stacked bore: 17 layers against its 16, cracked).
      std::sort(joints.begin(), joints.end());
      std::vector<double> levels{0.0};
      for (double j : joints)
        if (j > levels.back() + 1e-9 && j < 1 - 1e-9) levels.push_back(j);
      levels.push_back(1.0);
      auto share_of = [&](const gp_Pnt& p) { return (p.XYZ().Dot(plan.direction.XYZ()) - base) / h; };
      auto side_intervals = [&](double from, double to) -> std::optional<int> {
        for (const auto& chain : chains)
          for (const auto& e : chain) {
            auto [a, b] = std::minmax(share_of(BRep_Tool::Pnt(TopExp::FirstVertex(e))), share_of(BRep_Tool::Pnt(TopExp::LastVertex(e))));
            if (std::abs(a - from) < 1e-6 && std::abs(b - to) < 1e-6) return intervals.of(e);
          }
        return std::nullopt;
      };
      share.assign(1, 0.0);
      for (std::size_t k = 1; k < levels.size(); ++k) {
        const int m = side_intervals(levels[k - 1], levels[k]).value_or(edge_intervals((levels[k] - levels[k - 1]) * std::abs(h), intervals.size()));
        for (int j = 1; j <= m; ++j) share.push_back(levels[k - 1] + (levels[k] - levels[k - 1]) * j / m);
      }
      layers = int(share.size()) - 1;
    }
  }
  // Onto a curved target the layers stay square to the sweep as far as `flat`, then bend to the
  // target's shape over three times its depth's spread, so that the layers on the short side keep
  // two thirds of their thickness or more (a rod cut at 26.6 degrees: mean 0.915 -> 0.947, each
  // layer a share of its own way before).
  double flat = 0;
  if (plan.curved_target) {
    const double shortest = ways.empty() ? longest : *std::min_element(ways.begin(), ways.end());
    flat = std::max(0.0, shortest - 2 * (longest - shortest));
  }
  // Each node's share of its way at each layer, from the sides' shares: a node on an edge of the
  // source's outline between two sides' vertices (the edge a linking face rises from) takes
  // theirs in proportion to where it lies between them, so that it meets the nodes up that
  // face's sides; any other node, the outline nodes' by the inverse square of its distance to
  // each (so that a node beside a side split at other levels than the rest takes that side's
  // layers, not the far corners': the ring round the demo's z hole, 0.1 from a side split by
  // its neighbours at two heights, sheared 0.148 -> 0.706); the sides' corners' where no
  // outline node has shares.
  std::vector<std::vector<double>> node_share;
  // `out`: the mean of the weighted shares.
  auto blend = [&](std::vector<double>& out, const std::vector<std::pair<double, const std::vector<double>*>>& weighted) {
    out.assign(layers + 1, 0.0);
    double total = 0;
    for (const auto& [w, at] : weighted) total += w;
    for (const auto& [w, at] : weighted)
      for (int k = 0; k <= layers; ++k) out[k] += w / total * (*at)[k];
  };
  if (!side_shares.empty()) {
    node_share.resize(n);
    auto side_at = [&](const gp_Pnt& p) -> const std::vector<double>* {
      for (const auto& [v, at] : side_shares)
        if (v.Distance(p) <= 10 * merger.tolerance()) return &at;
      return nullptr;
    };
    // From a vertex of an outline edge, away from that edge along the outline, to the first
    // vertex a side leaves from (past vertices where none does: a neighbour's edge that ends on
    // a linking face before the target), and the length walked past the first.
    // (A segment between two pieces of a split source is on no outline: it is there twice.)
    std::map<std::pair<int, int>, int> segment_uses;
    for (const auto& seg : source.boundary) ++segment_uses[std::minmax(seg.a, seg.b)];
    std::map<const TopoDS_TShape*, std::vector<TopoDS_Edge>> outline_at;  // vertex -> outline edges
    for (const auto& seg : source.boundary) {
      if (segment_uses[std::minmax(seg.a, seg.b)] > 1) continue;
      for (const TopoDS_Vertex& v : {TopExp::FirstVertex(seg.edge), TopExp::LastVertex(seg.edge)}) {
        auto& list = outline_at[v.TShape().get()];
        if (std::none_of(list.begin(), list.end(), [&](const TopoDS_Edge& x) { return x.IsSame(seg.edge); })) list.push_back(seg.edge);
      }
    }
    auto side_from = [&](TopoDS_Vertex v, TopoDS_Edge e) -> std::pair<const std::vector<double>*, double> {
      double walked = 0;
      for (std::size_t step = 0; step <= source.boundary.size(); ++step) {
        if (const auto* at = side_at(BRep_Tool::Pnt(v))) return {at, walked};
        const auto& list = outline_at[v.TShape().get()];
        if (list.size() != 2) break;
        e = list[0].IsSame(e) ? list[1] : list[0];
        walked += GCPnts_AbscissaPoint::Length(BRepAdaptor_Curve(e));
        const TopoDS_Vertex first = TopExp::FirstVertex(e);
        v = first.IsSame(v) ? TopExp::LastVertex(e) : first;
      }
      return {nullptr, 0};
    };
    std::vector<bool> done(n, false);
    for (const auto& seg : source.boundary) {
      if (segment_uses[std::minmax(seg.a, seg.b)] > 1) continue;
      const TopoDS_Vertex va = TopExp::FirstVertex(seg.edge), vb = TopExp::LastVertex(seg.edge);
      const auto [sa, beyond_a] = side_from(va, seg.edge);
      const auto [sb, beyond_b] = side_from(vb, seg.edge);
      if (!sa || !sb) continue;
      const gp_Pnt a = BRep_Tool::Pnt(va), b = BRep_Tool::Pnt(vb);
      for (int node : {seg.a, seg.b}) {
        if (done[node]) continue;
        const gp_Pnt p(source.nodes[node][0], source.nodes[node][1], source.nodes[node][2]);
        const double da = p.Distance(a) + beyond_a, db = p.Distance(b) + beyond_b;
        blend(node_share[node], {{db / std::max(da + db, 1e-300), sa}, {da / std::max(da + db, 1e-300), sb}});
        done[node] = true;
      }
    }
    std::vector<std::pair<gp_Pnt, const std::vector<double>*>> known;
    for (std::size_t i = 0; i < n; ++i)
      if (done[i]) known.emplace_back(gp_Pnt(source.nodes[i][0], source.nodes[i][1], source.nodes[i][2]), &node_share[i]);
    if (known.empty())
      for (const auto& [v, at] : side_shares) known.emplace_back(v, &at);
    for (std::size_t i = 0; i < n; ++i) {
      if (done[i]) continue;
      const gp_Pnt p(source.nodes[i][0], source.nodes[i][1], source.nodes[i][2]);
      std::vector<std::pair<double, const std::vector<double>*>> weighted;
      for (const auto& [v, at] : known) weighted.push_back({1 / std::max(p.SquareDistance(v), 1e-300), at});
      blend(node_share[i], weighted);
    }
  }
  // A linking face that a volume meshed before (as its end: a neighbour swept across this one;
  // or as its side too) has its nodes where that mesh put them: a boundary node on it follows
  // the column of that mesh rising from it, where that differs from the share it has, and then
  // the inner nodes follow the boundary nodes' shares by the inverse square of distance (a
  // brick's two halves' tops, one swept onto the face between them, the other across it along
  // its own split side: cracked before along that face).
  if (!plan.curved_target && !plan.tapered && !plan.axis) {
    std::vector<std::vector<double>> walked(n);
    std::map<const QuadMesh*, std::vector<std::vector<int>>> next_to;  // each face mesh's, made once
    bool differs = false;
    for (const auto& seg : source.boundary) {
      const TopoDS_Face face = linking_face(seg.edge);
      if (face.IsNull()) continue;
      const QuadMesh* there = nullptr;
      for (const EndMeshes* meshes : {&meshed, &side_meshes})
        if (const auto it = meshes->find(face.TShape().get()); !there && it != meshes->end()) there = &it->second;
      if (!there) continue;
      auto [neighbours, fresh] = next_to.try_emplace(there);
      if (fresh) neighbours->second = edge_neighbours(there->nodes.size(), there->quads);
      for (int node : {seg.a, seg.b}) {
        if (!walked[node].empty()) continue;
        auto column = rising_column(*there, neighbours->second, source.nodes[node], plan.direction, layers, h, 10 * merger.tolerance());
        if (!column) continue;
        const auto& now = node_share.empty() ? share : node_share[node];
        for (int k = 0; k <= layers; ++k) differs |= std::abs((*column)[k] - now[k]) * std::abs(h) > merger.tolerance();
        walked[node] = std::move(*column);
      }
    }
    if (differs) {
      if (node_share.empty()) node_share.assign(n, share);
      for (std::size_t i = 0; i < n; ++i)
        if (!walked[i].empty()) node_share[i] = walked[i];
      std::vector<int> edge_nodes;
      for (std::size_t i = 0; i < n; ++i)
        if (fixed[i]) edge_nodes.push_back(int(i));
      for (std::size_t i = 0; i < n; ++i) {
        if (fixed[i]) continue;
        const gp_Pnt p(source.nodes[i][0], source.nodes[i][1], source.nodes[i][2]);
        std::vector<std::pair<double, const std::vector<double>*>> weighted;
        for (int b : edge_nodes) {
          const gp_Pnt q(source.nodes[b][0], source.nodes[b][1], source.nodes[b][2]);
          weighted.push_back({1 / std::max(p.SquareDistance(q), 1e-300), &node_share[b]});
        }
        blend(node_share[i], weighted);
      }
    }
  }
  // How far along the sweep a node whose whole way is `way` is at layer share t.
  auto along_sweep = [&](double way, double t) {
    const double level = t * longest;
    return level <= flat ? level : flat + (level - flat) * (way - flat) / (longest - flat);
  };
  std::vector<Handle(Geom_Surface)> curved_side(n);  // a boundary node's linking face, if not planar
  std::vector<bool> placed(n, false);                  // a tapered sweep's boundary nodes
  std::vector<double> total_weight(n, 0);              // an inner node's summed weights from them
  std::vector<MeshPoint> from, to;                     // the boundary nodes, at the source and target
  std::vector<int> from_node;                          // and their source node indices
  if (plan.tapered) {
    for (const auto& seg : source.boundary) {
      const TopoDS_Face face = linking_face(seg.edge);
      if (face.IsNull()) continue;
      for (int node : {seg.a, seg.b}) {
        if (placed[node] || climbs[node].empty()) continue;
        const auto& p = source.nodes[node];
        const gp_Pnt q = climbs[node].back().first;
        top[node] = {q.X(), q.Y(), q.Z()};
        if (climbs[node].size() == 1 && !planar(face)) curved_side[node] = BRep_Tool::Surface(face);
        placed[node] = true;
        from.push_back(p), to.push_back(top[node]), from_node.push_back(int(node));
      }
    }
    // Nodes on the targets' common curves carried down onto the source (the pieces' edges that
    // are not the solid's) go straight up onto them.
    for (const auto& seg : source.boundary) {
      if (!linking_face(seg.edge).IsNull()) continue;
      for (int node : {seg.a, seg.b}) {
        if (placed[node]) continue;
        const auto& p = source.nodes[node];
        top[node] = {p[0] + h * d.X(), p[1] + h * d.Y(), p[2] + h * d.Z()};
        placed[node] = true;
        from.push_back(p), to.push_back(top[node]), from_node.push_back(int(node));
      }
    }
    carry_inwards(source.nodes, placed, from, to, top, total_weight, plan.verdict.volume_id);
    // Where the ends differ much (a hole that widens to twice its radius through a slab, as
    // i02o_m2's countersink does), the inner nodes' share of the boundary's move can tangle the
    // target's quads. Tangled (a quad under 0.2), the moves are first evened out over the
    // mesh's edges (five passes: twenty gave the countersink's slab in the part 0.426 against
    // 0.510), then the target is smoothed in its plane, the boundary fixed, as a source face is
    // (the slab built in the test: 31 hexes inverted, then 0.585 / 0.831 smoothed, 0.635 /
    // 0.842 evened out first; no other tapered target here changes).
    // Kept only where it leaves the hexes from source to target no worse: a source's sliver (a
    // fillet's foot crossing a wall at 11 degrees, i09o_m9's flange) smoothed at the target
    // alone twists the hexes over it (8 inverted).
    const MeshPoint along{d.X(), d.Y(), d.Z()};
    const auto carried = top;
    if (planar_quad_quality(top, source.quads, along).min < 0.2) even_out_moves(source, fixed, top, 5);
    smooth_planar_quads(top, source.quads, fixed, along);
    if (worst_column(source, top, d * h) < worst_column(source, carried, d * h)) top = carried;
  }
  gp_Trsf step;  // a rotational sweep's turn from one layer to the next
  if (plan.axis) {
    step.SetRotation(*plan.axis, plan.angle / layers);
    gp_Trsf whole;
    whole.SetRotation(*plan.axis, plan.angle);
    for (std::size_t i = 0; i < n; ++i) {
      const gp_Pnt q = gp_Pnt(source.nodes[i][0], source.nodes[i][1], source.nodes[i][2]).Transformed(whole);
      top[i] = {q.X(), q.Y(), q.Z()};
    }
  }
  if (plan.tapered || plan.axis || plan.curved_target) {
    QuadMesh target_mesh = source;  // for a volume sharing the target, in place of the moved source
    target_mesh.nodes = top;
    for (const auto& f : plan.targets)
      meshed[f.TShape().get()] = quads_on(target_mesh, end.target_surface, ids.id(EntityKind::Surface, f), gp_Vec(0, 0, 0));
  }
  std::vector<int> id(n * (layers + 1));
  std::vector<MeshPoint> turned = source.nodes;  // a rotational sweep's layer k
  // A tapered sweep's side that is one curved edge from a vertex of the source to one of the
  // target (where a fillet along a wall meets a face round the wall's corner): the node at that
  // vertex goes up the edge, on both faces, not straight across (i07o_m7's plate: 0.099 off
  // the fillet).
  std::vector<std::optional<TopoDS_Edge>> side_edge(n);
  const double tol2 = 100 * merger.tolerance() * merger.tolerance();
  if (plan.tapered && !stacked)
    for (const auto& chain : chains) {
      if (chain.size() != 1 || BRepAdaptor_Curve(chain[0]).GetType() == GeomAbs_Line) continue;
      for (const TopoDS_Vertex& v : {TopExp::FirstVertex(chain[0]), TopExp::LastVertex(chain[0])}) {
        const gp_Pnt p = BRep_Tool::Pnt(v);
        for (std::size_t i = 0; i < n; ++i)
          if (placed[i] && p.SquareDistance(gp_Pnt(source.nodes[i][0], source.nodes[i][1], source.nodes[i][2])) <= tol2) side_edge[i] = chain[0];
      }
    }
  const bool curved_sides = std::any_of(from_node.begin(), from_node.end(), [&](int i) { return !curved_side[i].IsNull() || side_edge[i]; });
  std::vector<MeshPoint> layer(n);
  for (int k = 0; k <= layers; ++k) {
    const double t = share[k];
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = source.nodes[i];
      const double u = node_share.empty() || plan.curved_target ? t : node_share[i][k];
      MeshPoint q{p[0] + u * (top[i][0] - p[0]), p[1] + u * (top[i][1] - p[1]), p[2] + u * (top[i][2] - p[2])};
      if (plan.curved_target) {
        const double s = k == layers ? ways[i] : node_share.empty() ? along_sweep(ways[i], t) : node_share[i][k] * ways[i];
        q = {p[0] + s * d.X(), p[1] + s * d.Y(), p[2] + s * d.Z()};
      }
      if (plan.axis) {
        if (k > 0) {
          const gp_Pnt r = gp_Pnt(turned[i][0], turned[i][1], turned[i][2]).Transformed(step);
          turned[i] = {r.X(), r.Y(), r.Z()};
        }
        q = k == layers ? top[i] : turned[i];
      }
      layer[i] = q;
    }
    // A boundary node on a linking face that is not planar leaves the straight line between its
    // ends for the face; the layer's inner nodes follow what those did, spread as the target's
    // correction is (a ring whose outer wall bulges 0.3: mean 0.863 -> 0.868). A node at a
    // vertex whose side is one curved edge goes up that edge.
    // A node up a stack of linking faces goes straight across each from joint to joint, and
    // onto it too where it is not planar (a fillet).
    if (k > 0 && k < layers && (curved_sides || stacked)) {
      // Onto the face within the layer (the nearest point on the face would leave it: nodes
      // near a shallow end of a bulge rise towards the next layer): Newton steps in the
      // layer's plane to the face's tangent plane at the foot of the point on it.
      auto onto_in_layer = [&](gp_Pnt f, const Handle(Geom_Surface)& surface) -> std::optional<gp_Pnt> {
        const gp_Dir along(d);
        bool found = false;
        for (int iteration = 0; iteration < 8; ++iteration) {
          GeomAPI_ProjectPointOnSurf onto(f, surface);
          if (onto.NbPoints() == 0) break;
          found = true;
          const gp_Vec to_foot(f, onto.NearestPoint());
          const double gap = to_foot.Magnitude();
          if (gap < 1e-12) break;
          gp_Vec in_layer = to_foot / gap;  // the face's normal there, then its part in the layer
          in_layer -= gp_Vec(along) * in_layer.Dot(gp_Vec(along));
          if (in_layer.Magnitude() < 1e-6) break;  // the face is square to the sweep there
          f.Translate(in_layer.Normalized() * (gap / in_layer.Magnitude()));
        }
        if (!found) return std::nullopt;
        return f;
      };
      std::vector<std::pair<int, MeshPoint>> moved;  // (index in `from`, how far)
      for (std::size_t b = 0; b < from.size(); ++b) {
        const int i = from_node[b];
        std::optional<gp_Pnt> f;
        if (climbs[i].size() > 1) {
          // The joint below the layer and the one above (or the target), and its share between.
          gp_Pnt below(source.nodes[i][0], source.nodes[i][1], source.nodes[i][2]);
          double at = 0;
          for (const auto& [above, face] : climbs[i]) {
            const double next = (above.XYZ().Dot(plan.direction.XYZ()) - base) / h;
            if (t <= next + 1e-12 || &above == &climbs[i].back().first) {
              const double u = std::clamp((t - at) / std::max(next - at, 1e-300), 0.0, 1.0);
              f = gp_Pnt((1 - u) * below.XYZ() + u * above.XYZ());
              if (!planar(face)) f = onto_in_layer(*f, BRep_Tool::Surface(face));
              break;
            }
            below = above, at = next;
          }
        } else if (side_edge[i]) {
          f = point_at_level(*side_edge[i], plan.direction, base + t * h);
        } else if (!curved_side[i].IsNull()) {
          f = onto_in_layer(gp_Pnt(layer[i][0], layer[i][1], layer[i][2]), curved_side[i]);
        }
        if (!f) continue;
        moved.push_back({int(b), {f->X() - layer[i][0], f->Y() - layer[i][1], f->Z() - layer[i][2]}});
        layer[i] = {f->X(), f->Y(), f->Z()};
      }
      if (stacked) {
        // Up a stack the boundary leaves the straight way for good (a flared foot: the wall
        // draws in over the cone's height, then stands): each layer's inner nodes by that
        // layer's own least-squares affine map of the boundary (Knupp), and what it misses
        // spread as at the target. (Spreading only the boundary's moves off the straight way
        // tangled the flared tube.)
        std::vector<MeshPoint> there(from.size());
        for (std::size_t b = 0; b < from.size(); ++b) there[b] = layer[from_node[b]];
        std::vector<double> weights;
        carry_inwards(source.nodes, placed, from, there, layer, weights, plan.verdict.volume_id);
      } else {
        for (std::size_t i = 0; i < n; ++i) {
          if (placed[i] || !(total_weight[i] > 0)) continue;
          const auto& x = source.nodes[i];
          for (const auto& [b, by] : moved) {
            const double d2 = (x[0] - from[b][0]) * (x[0] - from[b][0]) + (x[1] - from[b][1]) * (x[1] - from[b][1]) +
                              (x[2] - from[b][2]) * (x[2] - from[b][2]);
            const double w = 1 / std::max(d2 * d2, 1e-300) / total_weight[i];
            for (int c = 0; c < 3; ++c) layer[i][c] += w * by[c];
          }
        }
      }
    }
    // Only nodes on the volume's boundary can meet another volume's: the others skip the merger.
    for (std::size_t i = 0; i < n; ++i) {
      if (k == 0 || k == layers || fixed[i]) {
        id[k * n + i] = merger.add(layer[i], nodes);
      } else {
        id[k * n + i] = int(nodes.size());
        nodes.push_back(layer[i]);
      }
    }
  }
  VolumeMesh vm;
  const double tol = 10 * merger.tolerance();
  auto spans_sweep = [&](const TopoDS_Face& f) {
    double lo = 1e300, hi = -1e300;
    for (TopExp_Explorer ex(f, TopAbs_VERTEX); ex.More(); ex.Next()) {
      const double l = BRep_Tool::Pnt(TopoDS::Vertex(ex.Current())).XYZ().Dot(plan.direction.XYZ());
      lo = std::min(lo, l), hi = std::max(hi, l);
    }
    return lo <= base + tol && hi >= base + h - tol;
  };
  // A turning sweep's linking face reaches its target, unless another volume's edge was imprinted
  // across it (the seam of a core's cylinder inside a ring): then it ends part of the way round.
  TopTools_IndexedMapOfShape on_target;
  if (plan.axis) TopExp::MapShapes(plan.targets[0], TopAbs_VERTEX, on_target);
  auto turns_to_target = [&](const TopoDS_Face& f) {
    for (TopExp_Explorer ex(f, TopAbs_VERTEX); ex.More(); ex.Next())
      if (on_target.Contains(ex.Current())) return true;
    return false;
  };
  // (Each face's box first: projecting onto a B-spline face costs a millisecond.)
  std::vector<Bnd_Box> linking_box(linking.size());
  for (std::size_t i = 0; i < linking.size(); ++i) {
    BRepBndLib::Add(linking[i], linking_box[i]);
    linking_box[i].Enlarge(tol);
  }
  // The linking face a hex's side lies on: the nearest whose surface its centre is within
  // `reach` of (a side on a curved face is a chord of it: its centre is off the face by the
  // sagitta, 0.025 for a side 2 wide round a radius of 20), its foot on the face.
  auto surface_on = [&](const gp_Pnt& p, double reach) {
    int nearest = 0;
    double best = reach;
    for (std::size_t i = 0; i < linking.size(); ++i) {
      const TopoDS_Face& f = linking[i];
      Bnd_Box box = linking_box[i];
      box.Enlarge(reach);
      if (box.IsOut(p)) continue;
      GeomAPI_ProjectPointOnSurf onto(p, BRep_Tool::Surface(f));
      if (onto.NbPoints() == 0 || onto.LowerDistance() > best) continue;
      if (BRepClass_FaceClassifier(f, onto.NearestPoint(), tol).State() == TopAbs_OUT) continue;
      nearest = ids.id(EntityKind::Surface, f), best = onto.LowerDistance();
    }
    return nearest;
  };
  const auto quads = turned_along(source.quads, source.nodes, d * h);
  // hex index of (quad, layer)
  for (int k = 0; k < layers; ++k)
    for (const auto& q : quads) {
      Hex hex;
      for (int c = 0; c < 4; ++c) hex[c] = id[k * n + q[c]], hex[c + 4] = id[(k + 1) * n + q[c]];
      vm.hexes.push_back(hex);
    }
  const int per_layer = int(quads.size());
  for (int qi = 0; qi < per_layer; ++qi) {
    if (end.source_surface[qi]) vm.sides[end.source_surface[qi]].push_back({qi, 4});
    if (end.target_surface[qi]) vm.sides[end.target_surface[qi]].push_back({(layers - 1) * per_layer + qi, 5});
  }
  // Which quad holds each boundary segment: the one with both nodes.
  std::map<std::pair<int, int>, int> quad_of_edge;
  for (int qi = 0; qi < per_layer; ++qi)
    for (int c = 0; c < 4; ++c) {
      const int a = quads[qi][c], b = quads[qi][(c + 1) % 4];
      quad_of_edge[{std::min(a, b), std::max(a, b)}] = qi;
    }
  for (const auto& seg : source.boundary) {
    const auto it = quad_of_edge.find({std::min(seg.a, seg.b), std::max(seg.a, seg.b)});
    const TopoDS_Face face = linking_face(seg.edge);
    if (it == quad_of_edge.end() || face.IsNull()) continue;
    const bool whole = plan.axis ? turns_to_target(face) : !plan.curved_target && spans_sweep(face);
    // The surface of the side a layer's hex has on the segment: the one its centre lies on, within
    // a quarter of the side's half diagonal (tol at least).
    auto side_surface = [&](int k) {
      const std::array<int, 4> corners{id[k * n + seg.a], id[k * n + seg.b], id[(k + 1) * n + seg.a], id[(k + 1) * n + seg.b]};
      gp_XYZ c(0, 0, 0);
      for (int node : corners) c += gp_XYZ(nodes[node][0], nodes[node][1], nodes[node][2]) / 4;
      double reach = tol;
      for (int node : corners) reach = std::max(reach, 0.25 * (gp_XYZ(nodes[node][0], nodes[node][1], nodes[node][2]) - c).Modulus());
      return surface_on(gp_Pnt(c), reach);
    };
    for (int k = 0; k < layers; ++k) {
      const int surface = whole ? ids.id(EntityKind::Surface, face) : side_surface(k);
      const int hex = k * per_layer + it->second;
      const int side = lateral_side(vm.hexes[hex], id[k * n + seg.a], id[k * n + seg.b]);
      if (side >= 0 && surface != 0) vm.sides[surface].push_back({hex, side});
    }
  }
  // Each linking face's quads, for the volumes after that have it as a side too (their layers
  // then follow its nodes up it).
  for (const auto& f : linking) {
    const auto sides = vm.sides.find(ids.id(EntityKind::Surface, f));
    if (sides == vm.sides.end() || side_meshes.count(f.TShape().get())) continue;
    QuadMesh m;
    std::map<int, int> renumber;
    for (const auto& side : sides->second) {
      std::array<int, 4> q = hex_side_nodes(vm.hexes[side.hex], side.side);
      for (int& k : q) {
        const auto [at, fresh] = renumber.try_emplace(k, int(m.nodes.size()));
        if (fresh) m.nodes.push_back(nodes[k]);
        k = at->second;
      }
      m.quads.push_back(q);
    }
    side_meshes[f.TShape().get()] = std::move(m);
  }
  return vm;
}

// Nodes of volumes left out are dropped, and the others renumbered in their order.
void drop_unused_nodes(HexMesh& mesh) {
  std::vector<int> renumber(mesh.nodes.size(), -1);
  for (const auto& h : mesh.hexes)
    for (int n : h) renumber[n] = 0;
  std::vector<MeshPoint> kept;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
    if (renumber[i] == 0) renumber[i] = int(kept.size()), kept.push_back(mesh.nodes[i]);
  for (auto& h : mesh.hexes)
    for (int& n : h) n = renumber[n];
  mesh.nodes = std::move(kept);
}

std::array<int, 4> sorted_key(std::array<int, 4> q) {
  std::sort(q.begin(), q.end());
  return q;
}

// Positions 0..keys.size() - 1 ordered so that equal keys are next to each other: bucketed by
// their first (least) node, a counting sort, then sorted within each bucket, which holds a few.
template <class Key>
std::vector<int> grouped_keys(const std::vector<Key>& keys, std::size_t node_count) {
  std::vector<int> start(node_count + 1, 0), order(keys.size());
  for (const auto& k : keys) ++start[k[0] + 1];
  for (std::size_t n = 0; n < node_count; ++n) start[n + 1] += start[n];
  std::vector<int> next(start.begin(), start.end() - 1);
  for (int i = 0; i < int(keys.size()); ++i) order[next[keys[i][0]]++] = i;
  for (std::size_t n = 0; n < node_count; ++n)
    std::sort(order.begin() + start[n], order.begin() + start[n + 1], [&](int a, int b) { return keys[a] < keys[b]; });
  return order;
}

// Edges of boundary hex faces (faces of one hex) that are not on exactly two of them. Bucketed by
// node, not a map nor one sort of all faces: this runs on every mesh (maps took 0.26 s of the
// 148k-hex demo's 0.70 s, a sort of its 890k faces 0.14 s of 0.75 s).
int open_boundary_edges(const HexMesh& mesh) {
  std::vector<std::array<int, 4>> keys;
  keys.reserve(6 * mesh.hexes.size());
  for (const auto& h : mesh.hexes)
    for (int s = 0; s < 6; ++s) keys.push_back(sorted_key(hex_side_nodes(h, s)));
  const auto faces = grouped_keys(keys, mesh.nodes.size());
  std::vector<std::array<int, 2>> rim;
  for (std::size_t i = 0, j = 0; i < faces.size(); i = j) {
    while (j < faces.size() && keys[faces[j]] == keys[faces[i]]) ++j;
    if (j - i != 1) continue;  // inside, or used three times (the conformity check's concern)
    const auto q = hex_side_nodes(mesh.hexes[faces[i] / 6], faces[i] % 6);
    for (int k = 0; k < 4; ++k) rim.push_back({std::min(q[k], q[(k + 1) % 4]), std::max(q[k], q[(k + 1) % 4])});
  }
  const auto edges = grouped_keys(rim, mesh.nodes.size());
  int open = 0;
  for (std::size_t i = 0, j = 0; i < edges.size(); i = j) {
    while (j < edges.size() && rim[edges[j]] == rim[edges[i]]) ++j;
    open += j - i != 2;
  }
  return open;
}

}  // namespace

SweepVerdict sweep_verdict(const Model& model, int volume_id) {
  const auto* v = model.impl().find_volume(volume_id);
  if (!v) throw ModelError("volume " + std::to_string(volume_id) + " does not exist");
  return plan_sweep(v->solid, model.impl().ids, volume_id).verdict;
}

// The plan's end faces, sources and targets, by shape: its other faces are its sides.
std::unordered_set<const TopoDS_TShape*> end_shapes(const SweepPlan& plan) {
  std::unordered_set<const TopoDS_TShape*> ends;
  for (const auto* list : {&plan.sources, &plan.targets})
    for (const auto& f : *list) ends.insert(f.TShape().get());
  return ends;
}

// A straight sweep's linking face's edges square to the sweep along `d` (all of each at one
// level), by level: what the sweep carries from one level to the next.
std::vector<std::pair<double, std::vector<TopoDS_Edge>>> edges_by_level(const TopoDS_Face& face, const gp_Dir& d, double tolerance) {
  std::vector<std::pair<double, std::vector<TopoDS_Edge>>> levels;
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge e = TopoDS::Edge(ex.Current());
    if (BRep_Tool::Degenerated(e)) continue;
    const auto a = edge_level(e, d, tolerance);
    if (!a) continue;
    auto at = std::find_if(levels.begin(), levels.end(), [&](const auto& l) { return std::abs(l.first - *a) <= tolerance; });
    if (at == levels.end()) at = levels.insert(levels.end(), {*a, {}});
    if (std::none_of(at->second.begin(), at->second.end(), [&](const TopoDS_Edge& x) { return x.IsSame(e); })) at->second.push_back(e);
  }
  return levels;
}

using LongSides = std::vector<std::pair<gp_XYZ, std::vector<TopoDS_Edge>>>;

// A face's straight edges along its longest one (or along `along`), by the line they lie on
// (each line's foot on the plane square to them through the origin): a strip's two long sides,
// each perhaps split.
LongSides long_sides(const TopoDS_Face& face, double tolerance, const gp_XYZ* along = nullptr) {
  std::vector<TopoDS_Edge> lines;
  TopoDS_Edge longest;
  double most = 0;
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge e = TopoDS::Edge(ex.Current());
    if (BRep_Tool::Degenerated(e) || BRepAdaptor_Curve(e).GetType() != GeomAbs_Line) continue;
    lines.push_back(e);
    if (const double l = BRep_Tool::Pnt(TopExp::FirstVertex(e)).Distance(BRep_Tool::Pnt(TopExp::LastVertex(e))); l > most) most = l, longest = e;
  }
  std::vector<std::pair<gp_XYZ, std::vector<TopoDS_Edge>>> sides;
  if (lines.empty()) return sides;
  const gp_XYZ d = along ? *along : gp_Vec(BRep_Tool::Pnt(TopExp::FirstVertex(longest)), BRep_Tool::Pnt(TopExp::LastVertex(longest))).Normalized().XYZ();
  for (const auto& e : lines) {
    const gp_XYZ a = BRep_Tool::Pnt(TopExp::FirstVertex(e)).XYZ(), b = BRep_Tool::Pnt(TopExp::LastVertex(e)).XYZ();
    const gp_XYZ foot = a - d * a.Dot(d);
    if ((b - d * b.Dot(d) - foot).Modulus() > tolerance) continue;  // not along the longest
    auto at = std::find_if(sides.begin(), sides.end(), [&](const auto& s) { return (s.first - foot).Modulus() <= tolerance; });
    if (at == sides.end()) at = sides.insert(sides.end(), {foot, {}});
    if (std::none_of(at->second.begin(), at->second.end(), [&](const TopoDS_Edge& x) { return x.IsSame(e); })) at->second.push_back(e);
  }
  return sides;
}

// The two long sides of each face of the model narrower than `size` (each face once), found
// with `tolerance_of` the volume's solid.
std::vector<LongSides> narrow_faces_sides(const Model::Impl& impl, double size,
                                          const std::function<double(const TopoDS_Shape&)>& tolerance_of) {
  std::vector<LongSides> narrow;
  std::unordered_set<const TopoDS_TShape*> seen;
  for (const auto& v : impl.volumes)
    for (TopExp_Explorer fx(v.solid, TopAbs_FACE); fx.More(); fx.Next()) {
      if (!seen.insert(fx.Current().TShape().get()).second) continue;
      auto sides = long_sides(TopoDS::Face(fx.Current()), tolerance_of(v.solid));
      if (sides.size() == 2 && (sides[1].first - sides[0].first).Modulus() < size) narrow.push_back(std::move(sides));
    }
  return narrow;
}

// The interval assignment over the merged model (core/interval_assignment.hpp): each sweep's
// sides as many intervals as one another; for a sweep from one face to one, each linking face
// as many along its target edges as along its source edges (a tapered sweep's smaller end, a
// turn's inner arc), a source face that submaps as many each way as the opposite way, and any
// face narrower than the size as many on its two long sides. (A curved target's sides are made equal too, for when one bounds a neighbour.) Many-to-one
// sweeps split their source by the targets' outlines, whose parts keep their own counts.
Intervals model_intervals(const Model::Impl& impl, const std::vector<SweepPlan>& plans, double size, int& unmet) {
  std::vector<EqualIntervals> constraints;
  std::vector<std::tuple<TopoDS_Edge, std::vector<TopoDS_Edge>, double>> split_edges;  // their edges along more than one piece (and the tolerance)
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const auto& plan = plans[i];
    if (!plan.verdict.sweepable) continue;
    const TopoDS_Shape& solid = impl.volumes[i].solid;
    const auto chains = side_chains(solid, plan.sources, plan.targets);
    for (std::size_t k = 1; k < chains.size(); ++k) constraints.push_back({chains[0], chains[k]});
    const auto ends = end_shapes(plan);
    // A straight sweep carries each linking face's edges square to it from level to level: as
    // many at each (a face between two slabs, its far end split by a cut that stops there).
    // Where the levels are split at different places, each edge as many as the pieces the
    // sweep's columns cut it into (core/level_pieces.hpp).
    if (!plan.axis && !plan.tapered && !plan.curved_target) {
      TopTools_IndexedMapOfShape solid_vertices;
      TopExp::MapShapes(solid, TopAbs_VERTEX, solid_vertices);
      std::vector<gp_Pnt> vertices;
      for (int k = 1; k <= solid_vertices.Extent(); ++k) vertices.push_back(BRep_Tool::Pnt(TopoDS::Vertex(solid_vertices(k))));
      const double tolerance = 10 * level_tolerance(solid);
      std::vector<TopoDS_Edge> pieces;
      for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) {
        if (ends.count(ex.Current().TShape().get())) continue;
        const auto levels = edges_by_level(TopoDS::Face(ex.Current()), plan.direction, tolerance);
        if (const auto spans = level_pieces(levels, vertices, plan.direction, tolerance, pieces)) {
          for (const auto& [edge, spanned] : *spans) {
            constraints.push_back({{edge}, spanned});
            if (spanned.size() > 1) split_edges.emplace_back(edge, spanned, tolerance);
          }
          continue;
        }
        for (std::size_t k = 1; k < levels.size(); ++k) constraints.push_back({levels[0].second, levels[k].second});
      }
    }
    if (plan.sources.size() != 1 || (plan.targets.size() != 1 && !plan.tapered) || plan.curved_target) continue;
    // A source face that submaps (its corners quarter turns: a rectangle, an L, a sector of a
    // ring) balances its opposite directions, and submaps instead of being paved (unless the
    // targets' common curves split it).
    if (const auto sides = plan.targets.size() == 1 ? submap_sides(plan.sources[0]) : std::nullopt) {
      std::array<std::vector<TopoDS_Edge>, 4> along;
      for (std::size_t k = 0; k < sides->edges.size(); ++k) along[sides->direction[k]].push_back(sides->edges[k]);
      constraints.push_back({along[0], along[2]});
      constraints.push_back({along[1], along[3]});
    } else if (plan.targets.size() == 1) {
      // A source face of four straight edges with a corner far from a quarter turn (i02o_m2's
      // foot beside the bore's thin end: 45 and 135 degrees) balances its opposite edges too, so
      // that it can map into parallelograms; planar_face_mesh rates that grid against paving.
      // (With curved edges as well, mal_vis's head fell from 0.846 to 0.130.) Only where opposite
      // edges are within twice each other's length: a brick's corner cut off at 45 degrees beside
      // a cut square to it left a trapezoid whose ends, 0.43 and 2.88 long, were given as many
      // intervals, and the triangle beside it, with 2, 2 and 4, paved at 0.382 (now 0.707).
      // (Within three times gave the same on the random cuts.)
      std::vector<TopoDS_Edge> edges;
      std::vector<gp_Vec> along;  // each edge's way round the face
      TopTools_IndexedMapOfShape wires;
      TopExp::MapShapes(plan.sources[0], TopAbs_WIRE, wires);
      if (wires.Extent() == 1)
        for (BRepTools_WireExplorer w(TopoDS::Wire(wires(1)), plan.sources[0]); w.More(); w.Next()) {
          edges.push_back(w.Current());
          const TopoDS_Vertex from = w.CurrentVertex(), first = TopExp::FirstVertex(w.Current());
          const TopoDS_Vertex to = from.IsSame(first) ? TopExp::LastVertex(w.Current()) : first;
          along.emplace_back(BRep_Tool::Pnt(from), BRep_Tool::Pnt(to));
        }
      // (Not a triangle with a neighbour's vertex on a side, where it runs on straight: that is
      // no corner, and the triangle scheme wants its own counts.)
      bool flat_corner = false;
      for (std::size_t k = 0; k < along.size(); ++k)
        flat_corner |= along[k].Magnitude() > 0 && along[(k + 1) % along.size()].Magnitude() > 0 &&
                       along[k].Normalized().Dot(along[(k + 1) % along.size()].Normalized()) > std::cos(kFlatTurn);
      if (edges.size() == 4 && !flat_corner &&
          std::all_of(edges.begin(), edges.end(), [](const TopoDS_Edge& e) { return BRepAdaptor_Curve(e).GetType() == GeomAbs_Line; })) {
        auto length = [](const TopoDS_Edge& e) { return GCPnts_AbscissaPoint::Length(BRepAdaptor_Curve(e)); };
        auto alike = [&](const TopoDS_Edge& a, const TopoDS_Edge& b) {
          const double la = length(a), lb = length(b);
          return std::max(la, lb) <= 2 * std::min(la, lb);
        };
        if (alike(edges[0], edges[2]) && alike(edges[1], edges[3])) {
          constraints.push_back({{edges[0]}, {edges[2]}});
          constraints.push_back({{edges[1]}, {edges[3]}});
        }
      }
    }
    const TopoDS_Compound target = compound_of(plan.targets);
    for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) {
      const TopoDS_Face& f = TopoDS::Face(ex.Current());
      if (ends.count(f.TShape().get())) continue;
      auto on_source = edges_on(f, plan.sources[0]), on_target = edges_on(f, target);
      if (!on_source.empty() && !on_target.empty()) constraints.push_back({std::move(on_source), std::move(on_target)});
      // A tapered sweep's face in a stack: its lower edges as many as its upper, so that a joint
      // has the count of the source's edges whose nodes climb to it (a core standing on a joint
      // of a bore meshes round it with the joint's own).
      else if (plan.tapered)
        if (const auto levels = lower_and_upper(f, plan.sources[0], target, plan.direction, 1e3 * level_tolerance(solid)))
          constraints.push_back({levels->first, levels->second});
    }
  }
  // Any face narrower than the size: its two long sides as many intervals, so that each can take
  // the other's nodes (place_carried_nodes) and the face meshes in one row.
  for (const auto& sides : narrow_faces_sides(impl, size, [](const TopoDS_Shape& solid) { return 10 * level_tolerance(solid); }))
    constraints.push_back({sides[0].second, sides[1].second});
  Intervals intervals(size);
  unmet = assign_intervals(intervals, constraints);
  // An edge along several pieces has their nodes, not its own even ones: the sweep's columns
  // stand there, and a neighbour meshing the edge must meet them.
  for (const auto& [edge, spanned, tolerance] : split_edges) {
    std::vector<int> counts;
    for (const auto& piece : spanned) counts.push_back(intervals.of(piece));
    auto nodes = nodes_along_pieces(edge, spanned, counts, tolerance);
    if (!intervals.nodes(edge) && int(nodes.size()) == intervals.of(edge) + 1) intervals.place(edge, std::move(nodes));
  }

  return intervals;
}

// Where the spacing of `nodes` (in order along a curve) changes: the nodes between two segments
// of different lengths.
std::vector<gp_Pnt> spacing_changes(const std::vector<gp_Pnt>& nodes, double tolerance) {
  std::vector<gp_Pnt> at;
  for (std::size_t k = 1; k + 1 < nodes.size(); ++k)
    if (std::abs(nodes[k].Distance(nodes[k - 1]) - nodes[k + 1].Distance(nodes[k])) > tolerance) at.push_back(nodes[k]);
  return at;
}

// Whether `after` keeps every place where the spacing of `before` changes and changes it at more:
// nodes carried onto a curve from a neighbour placed since, not a stale copy of its own (a face
// between two others carries nodes both ways; the one placed first would otherwise be carried
// back over the newer).
bool spacing_changes_within(const std::vector<gp_Pnt>& before, const std::vector<gp_Pnt>& after, double tolerance) {
  const auto old_changes = spacing_changes(before, tolerance), new_changes = spacing_changes(after, tolerance);
  if (new_changes.size() <= old_changes.size()) return false;
  return std::all_of(old_changes.begin(), old_changes.end(), [&](const gp_Pnt& p) {
    return std::any_of(new_changes.begin(), new_changes.end(), [&](const gp_Pnt& q) { return p.Distance(q) <= tolerance; });
  });
}

// Where straight sweeps put the nodes of curves square to them. Across a linking face a
// straight sweep carries the nodes of the face's edges at one level (square to the sweep) to the
// same places at every other level; so an edge at one level that spans a vertex of the edges at
// another (a neighbour's cut reaching one side of the face only) has their nodes, unevenly
// spaced, not its own even ones (a slab swept along y over a block swept along x, the slab's
// front edge split by a cut below it: the block's far edge under the slab takes the cut's
// nodes, and so do its layers; a face whose levels are split at different places has had its
// pieces' nodes since the interval assignment, core/level_pieces.hpp). Along the sweep, a
// linking face's two sides have their nodes
// at the same places too: a side split by a neighbour's vertex gives the other side its nodes,
// rather than the layers between blending from one to the other, which a sweep across the face
// could not meet (bench/random_cuts with up to seven cuts, seed 1 trial 119: 5 nonconformal
// surfaces). So do any face's two long sides where it is narrower than the size: a slab thinner
// than the size, one face split by a neighbour's cut, the other not, would shear its hexes from
// the split side's nodes to the other's evenly spaced ones (seed 3 trial 48, a slab 0.03 thick
// at size 0.25: 0.225); the other side takes them, at the same shares of its length (the
// interval assignment gives the two sides as many), and the volume beyond it spreads the
// difference over its own height. Repeated while it places more: a placed edge
// carries its nodes across the next sweep's faces. An edge keeps the nodes carried onto it
// unless later ones keep every change of their spacing and add more (the demo's block cut thin
// through its y hole: a curve took one cut's nodes from below and another's from above later,
// and the block under it, its foot having taken the first alone, cracked against the block
// beside it).
void place_carried_nodes(const Model::Impl& impl, const std::vector<SweepPlan>& plans, Intervals& intervals, double tolerance) {
  // `nodes` placed on `e` where they are not its nodes now and, if those were placed before, keep
  // every change of their spacing and add more. Returns whether it placed them.
  auto place_if_newer = [&](const TopoDS_Edge& e, std::vector<gp_Pnt> nodes) {
    if (const auto* placed = intervals.nodes(e); placed && !spacing_changes_within(*placed, nodes, tolerance)) return false;
    const auto now = edge_nodes(e, intervals, TopExp::FirstVertex(e));
    bool differs = now.size() != nodes.size();
    for (std::size_t k = 0; k < nodes.size() && !differs; ++k) differs = nodes[k].Distance(now[k]) > tolerance;
    if (differs) intervals.place(e, std::move(nodes));
    return differs;
  };
  // The nodes of `from`, each `moved`, onto each edge of `onto` they lie along from end to end,
  // where they are as many as its nodes and not evenly spaced. Returns whether it placed any.
  auto carry = [&](const std::vector<TopoDS_Edge>& from, const std::function<gp_Pnt(const gp_Pnt&)>& moved,
                   const std::vector<TopoDS_Edge>& onto) {
    std::vector<gp_Pnt> carried;
    for (const auto& e : from)
      for (const auto& p : edge_nodes(e, intervals, TopExp::FirstVertex(e))) {
        const gp_Pnt q = moved(p);
        if (std::none_of(carried.begin(), carried.end(), [&](const gp_Pnt& c) { return c.Distance(q) <= tolerance; })) carried.push_back(q);
      }
    bool placed_any = false;
    for (const auto& e : onto) {
      auto nodes = points_along(e, carried, tolerance);
      if (int(nodes.size()) == intervals.of(e) + 1) placed_any |= place_if_newer(e, std::move(nodes));
    }
    return placed_any;
  };
  // Two parallel sides (long_sides): each one's nodes onto the other at the same shares of its
  // length (moved straight across where their ends are square: a strip whose ends are at 45
  // degrees to it has its sides' ends apart along it, and no node moved across lands on the
  // other's end).
  auto carry_between = [&](const LongSides& sides) {
    const TopoDS_Edge& e = sides[0].second.front();
    const gp_XYZ d = gp_Vec(BRep_Tool::Pnt(TopExp::FirstVertex(e)), BRep_Tool::Pnt(TopExp::LastVertex(e))).Normalized().XYZ();
    auto extent = [&](const std::vector<TopoDS_Edge>& edges) {  // the side's least and greatest reach along d
      std::pair<double, double> r{INFINITY, -INFINITY};
      for (const auto& x : edges)
        for (const TopoDS_Vertex& v : {TopExp::FirstVertex(x), TopExp::LastVertex(x)}) {
          const double a = BRep_Tool::Pnt(v).XYZ().Dot(d);
          r = {std::min(r.first, a), std::max(r.second, a)};
        }
      return r;
    };
    auto onto = [&](const auto& from, const auto& to) {
      const auto [a0, a1] = extent(from.second);
      const auto [b0, b1] = extent(to.second);
      const auto at_share = [&](const gp_Pnt& p) { return gp_Pnt(to.first + d * (b0 + (p.XYZ().Dot(d) - a0) / (a1 - a0) * (b1 - b0))); };
      return carry(from.second, at_share, to.second);
    };
    const bool one = onto(sides[0], sides[1]);
    const bool other = onto(sides[1], sides[0]);
    return one || other;
  };
  const auto narrow = narrow_faces_sides(impl, intervals.size(), [&](const TopoDS_Shape&) { return tolerance; });
  for (int pass = 0; pass < 4; ++pass) {
    bool placed_any = false;
    for (std::size_t i = 0; i < plans.size(); ++i) {
      const SweepPlan& plan = plans[i];
      if (!plan.verdict.sweepable || plan.axis || plan.tapered || plan.curved_target) continue;
      const gp_XYZ d = plan.direction.XYZ();
      const auto ends = end_shapes(plan);
      for (TopExp_Explorer fx(impl.volumes[i].solid, TopAbs_FACE); fx.More(); fx.Next()) {
        if (ends.count(fx.Current().TShape().get())) continue;
        const TopoDS_Face face = TopoDS::Face(fx.Current());
        const auto levels = edges_by_level(face, plan.direction, tolerance);
        for (std::size_t from = 0; from < levels.size(); ++from)
          for (std::size_t to = 0; to < levels.size(); ++to)
            if (to != from) {
              const gp_Vec move(d * (levels[to].first - levels[from].first));
              placed_any |= carry(levels[from].second, [&](const gp_Pnt& p) { return p.Translated(move); }, levels[to].second);
            }
        const auto sides = long_sides(face, tolerance, &d);  // its sides along the sweep
        if (sides.size() == 2) placed_any |= carry_between(sides);
      }
    }
    // Any face narrower than the size, its two long sides' nodes at the same places.
    for (const auto& sides : narrow) placed_any |= carry_between(sides);
    if (!placed_any) break;
  }
}

// The faces at an end of a sweep whose other end is several faces, each with those plans: the
// other end's outlines split such a face, so only that sweep can lay its mesh. And on through
// straight one-to-one sweeps, which copy the split from end to end: the far end of one from such
// a face, with that plan (a slab under a block swept onto it from two faces: its bottom too).
std::unordered_map<const TopoDS_TShape*, std::vector<std::size_t>> split_ends(const std::vector<SweepPlan>& plans) {
  std::unordered_map<const TopoDS_TShape*, std::vector<std::size_t>> of;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const auto& p = plans[i];
    if (!p.verdict.sweepable) continue;
    if (p.targets.size() > 1)
      for (const auto& f : p.sources) of[f.TShape().get()].push_back(i);
    if (p.sources.size() > 1)
      for (const auto& f : p.targets) of[f.TShape().get()].push_back(i);
  }
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < plans.size(); ++i) {
      const auto& p = plans[i];
      if (!p.verdict.sweepable || p.sources.size() != 1 || p.targets.size() != 1 || p.tapered || p.axis || p.curved_target) continue;
      for (const auto& [from, to] : {std::pair{p.sources[0], p.targets[0]}, std::pair{p.targets[0], p.sources[0]}}) {
        const auto it = of.find(from.TShape().get());
        if (it == of.end() || std::all_of(it->second.begin(), it->second.end(), [&](std::size_t j) { return j == i; })) continue;
        auto& at = of[to.TShape().get()];
        if (std::find(at.begin(), at.end(), i) == at.end()) at.push_back(i), grew = true;
      }
    }
  }
  return of;
}

// A volume's nodes on the curves it shares, placed on them (Intervals::place) where they are not
// the nodes the curves' counts and placed nodes give: a volume meshed later then takes them,
// whatever it meets them with (a wing under a wall swept up onto the wall's foot and a fresh
// piece beside it: the wall, swept across the foot, had laid its own row along the curve between
// them, which the piece did not meet; i03o_m3 cut in 33, four volumes refused so).
void place_meshed_nodes(const TopoDS_Shape& solid, const VolumeMesh& vm, const std::vector<MeshPoint>& nodes,
                        const std::unordered_set<const TopoDS_TShape*>& shared_edges, Intervals& intervals, double tolerance) {
  std::vector<int> on;  // the volume's nodes on its surfaces
  for (const auto& [surface, list] : vm.sides)
    for (const auto& s : list)
      for (int node : hex_side_nodes(vm.hexes[s.hex], s.side)) on.push_back(node);
  std::sort(on.begin(), on.end());
  on.erase(std::unique(on.begin(), on.end()), on.end());
  std::vector<gp_Pnt> points;
  for (int node : on) points.emplace_back(nodes[node][0], nodes[node][1], nodes[node][2]);
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(solid, TopAbs_EDGE, edges);
  for (int i = 1; i <= edges.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(edges(i));
    if (!shared_edges.count(e.TShape().get())) continue;
    auto along = points_along(e, points, tolerance);
    if (along.size() < 2) continue;
    const auto now = edge_nodes(e, intervals, TopExp::FirstVertex(e));
    bool differs = now.size() != along.size();
    for (std::size_t k = 0; k < along.size() && !differs; ++k) differs = along[k].Distance(now[k]) > tolerance;
    if (!differs) continue;
    intervals.set(e, int(along.size()) - 1);
    intervals.place(e, std::move(along));
  }
}

// How each node may move and stay on the model's surfaces (core/hex_smoothing.hpp): inside a
// volume, anywhere; on one planar surface, within its plane; where two planar surfaces at an
// angle meet, along their line; elsewhere (on a curved surface, where coplanar surfaces meet, at
// a vertex) not at all. `sides`: each surface's hex sides, both volumes' on a surface between two.
// (A side on the mesh's boundary that no surface holds, of a hex of `poor` or one beside it,
// keeps its nodes where they are: without its surface, a node on its edge would seem to lie on
// one plane.)
std::vector<NodeFreedom> node_freedom(const Model::Impl& impl, const HexMesh& mesh, const std::map<int, std::vector<HexSide>>& sides,
                                      const std::vector<int>& poor) {
  std::map<int, std::optional<gp_Dir>> plane_normal;  // surface ID -> its plane's normal, none when curved
  for (const auto& v : impl.volumes)
    for (TopExp_Explorer ex(v.solid, TopAbs_FACE); ex.More(); ex.Next()) {
      const BRepAdaptor_Surface surface(TopoDS::Face(ex.Current()));
      plane_normal[impl.ids.id(EntityKind::Surface, ex.Current())] =
          surface.GetType() == GeomAbs_Plane ? std::optional<gp_Dir>(surface.Plane().Axis().Direction()) : std::nullopt;
    }
  std::vector<std::vector<int>> on(mesh.nodes.size());  // node -> the surfaces it lies on
  for (const auto& [surface, list] : sides)
    for (const auto& side : list)
      for (int node : hex_side_nodes(mesh.hexes[side.hex], side.side)) on[node].push_back(surface);
  std::vector<bool> stays(mesh.nodes.size(), false);
  {
    std::vector<unsigned char> held(mesh.hexes.size(), 0);  // hex -> its sides a surface holds, one bit each
    for (const auto& [surface, list] : sides)
      for (const auto& side : list) held[side.hex] |= (1 << side.side);
    std::unordered_map<int, std::vector<int>> hexes_at;  // node -> every hex using it, for the nodes of poor hexes
    for (int h : poor)
      for (int n : mesh.hexes[h]) hexes_at.try_emplace(n);
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
      for (int n : mesh.hexes[h])
        if (const auto it = hexes_at.find(n); it != hexes_at.end()) it->second.push_back(int(h));
    std::vector<int> near;  // the poor hexes and every other hex at a node of theirs
    for (const auto& [node, list] : hexes_at) near.insert(near.end(), list.begin(), list.end());
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for (int h : near)
      for (int side = 0; side < 6; ++side) {
        if (held[h] & (1 << side)) continue;
        const auto q = hex_side_nodes(mesh.hexes[h], side);
        const auto at = hexes_at.find(q[0]);
        if (at == hexes_at.end()) continue;  // (no node of a poor hex: none of these moves)
        bool shared = false;
        for (int other : at->second)
          if (other != h && std::all_of(q.begin(), q.end(), [&](int n) {
                return std::find(mesh.hexes[other].begin(), mesh.hexes[other].end(), n) != mesh.hexes[other].end();
              }))
            shared = true;
        if (!shared)
          for (int n : q) stays[n] = true;
      }
  }
  auto unit = [](const gp_Dir& d) { return MeshPoint{d.X(), d.Y(), d.Z()}; };
  std::vector<NodeFreedom> freedom(mesh.nodes.size());
  for (std::size_t n = 0; n < on.size(); ++n) {
    if (stays[n]) continue;
    auto& surfaces = on[n];
    std::sort(surfaces.begin(), surfaces.end());
    surfaces.erase(std::unique(surfaces.begin(), surfaces.end()), surfaces.end());
    if (surfaces.empty()) {
      freedom[n] = {3, {MeshPoint{1, 0, 0}, MeshPoint{0, 1, 0}, MeshPoint{0, 0, 1}}};
      continue;
    }
    std::vector<gp_Dir> normals;  // distinct up to sign
    bool curved = false;
    for (int s : surfaces) {
      const auto it = plane_normal.find(s);
      if (it == plane_normal.end() || !it->second) {
        curved = true;
        break;
      }
      if (std::none_of(normals.begin(), normals.end(), [&](const gp_Dir& m) { return m.IsParallel(*it->second, 1e-9); }))
        normals.push_back(*it->second);
    }
    if (curved) continue;
    if (normals.size() == 1 && surfaces.size() == 1) {
      const gp_Dir& z = normals[0];
      const gp_Dir x = std::abs(z.X()) < 0.9 ? gp_Dir(gp_Vec(z).Crossed(gp_Vec(1, 0, 0))) : gp_Dir(gp_Vec(z).Crossed(gp_Vec(0, 1, 0)));
      freedom[n] = {2, {unit(x), unit(z.Crossed(x)), MeshPoint{}}};
    } else if (normals.size() == 2) {
      freedom[n] = {1, {unit(normals[0].Crossed(normals[1])), MeshPoint{}, MeshPoint{}}};
    }
  }
  return freedom;
}

MeshResult mesh_model(const Model& model, const MeshOptions& options) {
  if (model.empty()) throw ModelError("mesh: the model has no volumes");
  const auto start = std::chrono::steady_clock::now();
  const auto& impl = model.impl();
  const auto summary = model.summary();
  MeshResult r;
  r.size = options.size > 0 ? options.size : std::cbrt(summary.volume / 2000);
  if (!(r.size > 0) || !std::isfinite(r.size)) throw ModelError("mesh: size must be a positive number");
  const double diagonal = std::hypot(summary.bbox[3] - summary.bbox[0], summary.bbox[4] - summary.bbox[1],
                                     summary.bbox[5] - summary.bbox[2]);
  // Nodes merge within 1e-7 of the model's diagonal, or within twice its largest vertex or edge
  // tolerance, where each of two nodes may lie that far off the curve they share (the STEP rod's
  // end circle, 4.5e-5: a cut's vertex on it, carried along the sweep, missed the same vertex
  // meshed from the other end, and the two pieces either side cracked apart). At most a
  // thousandth of the size, so that a sloppy file cannot merge a hex's own nodes.
  double cad_tolerance = 0;
  for (const auto& v : impl.volumes)
    for (const auto kind : {TopAbs_VERTEX, TopAbs_EDGE}) cad_tolerance = std::max(cad_tolerance, BRep_Tool::MaxTolerance(v.solid, kind));
  const double level = std::max(1e-9, 1e-7 * diagonal);
  NodeMerger merger(std::max(level, std::min(2 * cad_tolerance, 1e-3 * r.size)), level);
  // How far a node may lie off the surface it meshes: a hundredth of the size (the pump cover's
  // B-spline fillets, turned as surfaces of revolution, are 0.0004 of it off; a fillet meshed as
  // the sharp edge it rounds, 0.4).
  const double off_surface_tolerance = 0.01 * r.size;
  std::map<int, std::vector<HexSide>> sides;
  std::map<int, int> surface_volumes;  // surface id -> volumes meshed that bound it
  EndMeshes meshed, side_meshes;  // the end faces' meshes, and the linking faces'
  // Volumes are meshed outward from the first: next, the one with most end faces already meshed
  // (then the first in the model), so that a face between two volumes is meshed once and carried
  // through (a slab between two others, meshed after both, would have two meshes to match).
  std::vector<SweepPlan> plans;
  for (const auto& v : impl.volumes) plans.push_back(plan_sweep(v.solid, impl.ids, v.id));
  // A volume that sweeps as well from a face another sweep splits as along it does so, taking the
  // split, where its layers would lay that face whole (a box beside a slab swept onto two pieces,
  // mapped across it: 1 nonconformal surface, 36 open edges; a block under a corner swept onto
  // its top from two faces, swept along x: that one not meshed).
  // (Again while any changes, a volume turned so passing the split on to the next; a bounded
  // number of times, should two splits turn one volume back and forth.)
  std::size_t passes = 0;
  for (bool turned = true; turned && passes++ < 2 * plans.size();) {
    turned = false;
    const auto split = split_ends(plans);
    for (std::size_t i = 0; i < plans.size() && !turned; ++i) {
      if (!plans[i].verdict.sweepable) continue;
      const auto ends = end_shapes(plans[i]);
      for (TopExp_Explorer ex(impl.volumes[i].solid, TopAbs_FACE); ex.More() && !turned; ex.Next())
        if (!ends.count(ex.Current().TShape().get()) && split.count(ex.Current().TShape().get())) {
          const TopoDS_Face face = TopoDS::Face(ex.Current());
          auto from_it = plan_sweep(impl.volumes[i].solid, impl.ids, impl.volumes[i].id, &face);
          if (from_it.verdict.sweepable && end_shapes(from_it).count(face.TShape().get())) plans[i] = std::move(from_it), turned = true;
        }
    }
  }
  // A volume whose ends are all sides of other volumes' sweeps, those all along one direction
  // across its own, sweeps along theirs where it can (a slab 3.1 thick cut from mal_vis's head
  // beside its decomposition's x = 30: swept along x between two z-sweeps' sides, whose layered
  // meshes its ends could not both meet: 2 nonconformal surfaces, 20 open edges).
  {
    std::unordered_map<const TopoDS_TShape*, std::vector<std::pair<std::size_t, gp_Dir>>> side_of;  // face -> (volume, its sweep)
    for (std::size_t j = 0; j < plans.size(); ++j) {
      if (!plans[j].verdict.sweepable || plans[j].axis) continue;
      const auto ends = end_shapes(plans[j]);
      for (TopExp_Explorer ex(impl.volumes[j].solid, TopAbs_FACE); ex.More(); ex.Next())
        if (!ends.count(ex.Current().TShape().get())) side_of[ex.Current().TShape().get()].push_back({j, plans[j].direction});
    }
    for (std::size_t i = 0; i < plans.size(); ++i) {
      if (!plans[i].verdict.sweepable || plans[i].axis) continue;
      std::optional<gp_Dir> theirs;
      bool all_sides = true;
      for (const auto* list : {&plans[i].sources, &plans[i].targets})
        for (const auto& f : *list) {
          bool side = false;
          if (const auto it = side_of.find(f.TShape().get()); it != side_of.end())
            for (const auto& [j, d] : it->second) {
              if (j == i) continue;
              if (!theirs) theirs = d;
              all_sides &= d.IsParallel(*theirs, 1e-6);
              side = true;
            }
          all_sides &= side;
        }
      if (!all_sides || !theirs || theirs->IsParallel(plans[i].direction, 1e-6)) continue;
      for (TopExp_Explorer ex(impl.volumes[i].solid, TopAbs_FACE); ex.More(); ex.Next()) {
        const TopoDS_Face face = TopoDS::Face(ex.Current());
        const auto n = planar_outward_normal(face);
        if (!n || !n->IsParallel(*theirs, 1e-6)) continue;
        auto along = plan_sweep(impl.volumes[i].solid, impl.ids, impl.volumes[i].id, &face);
        if (along.verdict.sweepable && along.direction.IsParallel(*theirs, 1e-6)) {
          plans[i] = std::move(along);
          break;
        }
      }
    }
  }
  Intervals intervals = model_intervals(impl, plans, r.size, r.unmet_interval_constraints);
  place_carried_nodes(impl, plans, intervals, 10 * merger.tolerance());
  // Curves of more than one volume: where a neighbour's mesh meets this one's.
  std::unordered_set<const TopoDS_TShape*> shared_edges;
  {
    std::unordered_map<const TopoDS_TShape*, int> volumes_on;
    for (const auto& v : impl.volumes) {
      TopTools_IndexedMapOfShape edges;
      TopExp::MapShapes(v.solid, TopAbs_EDGE, edges);
      for (int i = 1; i <= edges.Extent(); ++i)
        if (++volumes_on[edges(i).TShape().get()] == 2) shared_edges.insert(edges(i).TShape().get());
    }
  }
  // Of those with none, a sweep onto a curved end of several faces goes first (the curves it
  // carries onto its source would not meet a neighbour's nodes), then the one with most end
  // faces: a many-to-one sweep lays its ends' meshes from its own pieces, which its one-to-one
  // neighbours then take (the other way, a neighbour's mesh on a face cut into pieces cannot be
  // taken).
  // But first, a volume waits while an end of it is a side of another still to come, however
  // many of its ends are ready: that one's layers will put rows of nodes across the face, which
  // this one can take but not make (a block swept onto two blocks' faces, one of them the side of
  // a block swept across it: cracked where it went first, its other end being ready).
  std::unordered_map<const TopoDS_TShape*, std::vector<std::size_t>> side_of;  // face -> the plans it is a side of
  for (std::size_t i = 0; i < plans.size(); ++i) {
    if (!plans[i].verdict.sweepable) continue;
    const auto ends = end_shapes(plans[i]);
    for (TopExp_Explorer ex(impl.volumes[i].solid, TopAbs_FACE); ex.More(); ex.Next())
      if (!ends.count(ex.Current().TShape().get())) side_of[ex.Current().TShape().get()].push_back(i);
  }
  // And a volume waits while an end of it is a face at an end of a sweep whose other end is
  // several: that one's pieces' outlines split the face (a slab swept along a hole between a
  // block and two others stacked: the block, first, meshed the face whole, and the slab could
  // not take it; the same with two pieces at each end, split at different heights). When the
  // volumes wait on each other in a circle, one waiting only for rows to match goes before one
  // waiting for such a split: a mesh that does not split a face cannot be taken at all.
  auto split_end_of = split_ends(plans);
  // And a volume waits rather than mesh an end that is an end of another still to come whose
  // other end is meshed: that one would have two meshes to match (a slab swept between a block
  // meshed before it and a block swept onto it and the slab's neighbour, the latter first).
  std::unordered_map<const TopoDS_TShape*, std::vector<std::size_t>> end_of;  // face -> the plans it is an end of
  for (std::size_t i = 0; i < plans.size(); ++i)
    if (plans[i].verdict.sweepable)
      for (const auto* ends : {&plans[i].sources, &plans[i].targets})
        for (const auto& f : *ends) end_of[f.TShape().get()].push_back(i);
  std::vector<bool> done(plans.size(), false);
  // Whether plan j's end opposite its end f is meshed, or will be by the layers of another
  // still to come that has it for a side (a block swept onto a face a neighbour swept across it
  // lays: the block's other end, meshed first by the one before it along the sweep, differed).
  auto other_end_meshed = [&](std::size_t j, const TopoDS_Face& f) {
    const auto& sources = plans[j].sources;
    const bool from_source = std::any_of(sources.begin(), sources.end(), [&](const TopoDS_Face& g) { return g.IsSame(f); });
    const auto& other = from_source ? plans[j].targets : sources;
    return std::any_of(other.begin(), other.end(), [&](const TopoDS_Face& g) {
      if (meshed.count(g.TShape().get()) || side_meshes.count(g.TShape().get())) return true;
      const auto it = side_of.find(g.TShape().get());
      return it != side_of.end() && std::any_of(it->second.begin(), it->second.end(), [&](std::size_t k) { return k != j && !done[k]; });
    });
  };
  auto priority = [&](std::size_t i) {
    const SweepPlan& p = plans[i];
    int ready = 0, waits = 0, split_waits = 0;
    for (const auto* ends : {&p.sources, &p.targets})
      for (const auto& f : *ends) {
        const bool fresh = !meshed.count(f.TShape().get());
        ready += int(!fresh);
        for (const auto* before : {&side_of, &split_end_of})
          if (const auto it = before->find(f.TShape().get()); it != before->end())
            for (std::size_t j : it->second) {
              waits += int(j != i && !done[j]);
              split_waits += int(before == &split_end_of && j != i && !done[j]);
            }
        if (fresh)
          for (std::size_t j : end_of[f.TShape().get()]) waits += int(j != i && !done[j] && other_end_meshed(j, f));
      }
    return std::make_tuple(waits == 0, split_waits == 0, ready, (p.curved_target || p.tapered) && p.targets.size() > 1, -waits,
                           p.sources.size() + p.targets.size());
  };
  r.volumes.resize(plans.size());
  for (std::size_t step = 0; step < plans.size(); ++step) {
    std::size_t next = plans.size();
    std::tuple<bool, bool, int, bool, int, std::size_t> best{false, false, -1, false, 0, 0};
    for (std::size_t i = 0; i < plans.size(); ++i)
      if (!done[i] && plans[i].verdict.sweepable && (next == plans.size() || priority(i) > best)) next = i, best = priority(i);
    if (next == plans.size())  // the unsweepable ones, in order
      next = std::size_t(std::find(done.begin(), done.end(), false) - done.begin());
    done[next] = true;
    const auto& v = impl.volumes[next];
    VolumeMeshReport report;
    auto plan = std::move(plans[next]);
    // A tapered or turning sweep places its target from its source: when a volume meshed
    // before holds the target's mesh (and not the source's), the sweep starts from it instead.
    if (plan.verdict.sweepable && (plan.tapered || plan.axis) && !plan.targets.empty() &&
        meshed.count(plan.targets[0].TShape().get()) && !meshed.count(plan.sources[0].TShape().get()))
      if (auto back = reversed(plan, v.solid, impl.ids)) plan = std::move(*back);
    report.verdict = plan.verdict;
    if (plan.verdict.sweepable) {
      // One volume that fails (a face Gmsh cannot quad-mesh, an inverted hex) is reported and
      // left out; the others are still meshed.
      VolumeMesh vm;
      try {
        vm = sweep_volume(plan, v.solid, impl.ids, intervals, shared_edges, merger, r.mesh.nodes, meshed, side_meshes,
                          r.seconds_surfaces, options.rings);
      } catch (const ModelError& e) {
        report.verdict.sweepable = false;
        report.verdict.reason = "volume " + std::to_string(v.id) + " not meshed: " + e.what();
      } catch (const Standard_Failure& e) {
        report.verdict.sweepable = false;
        report.verdict.reason = "volume " + std::to_string(v.id) + " not meshed: OpenCASCADE failed (" +
                                (e.GetMessageString() ? e.GetMessageString() : "no message") + ")";
      }
      // Every node on a surface of the volume lies on it: a block laid beside its geometry (an
      // end mesh moved onto a face it does not fit) is conformal and closed all the same.
      if (report.verdict.sweepable) {
        std::map<int, TopoDS_Face> faces;  // by surface ID
        for (TopExp_Explorer ex(v.solid, TopAbs_FACE); ex.More(); ex.Next())
          faces[impl.ids.id(EntityKind::Surface, ex.Current())] = TopoDS::Face(ex.Current());
        for (const auto& [surface, list] : vm.sides) {
          std::vector<int> on;
          for (const auto& s : list)
            for (int node : hex_side_nodes(vm.hexes[s.hex], s.side)) on.push_back(node);
          std::sort(on.begin(), on.end());
          on.erase(std::unique(on.begin(), on.end()), on.end());
          std::vector<gp_Pnt> points;
          for (int node : on) points.emplace_back(r.mesh.nodes[node][0], r.mesh.nodes[node][1], r.mesh.nodes[node][2]);
          const auto face = faces.find(surface);
          const double off = face == faces.end() ? 0 : farthest_from_surface(face->second, points);
          if (off > off_surface_tolerance) {
            report.verdict.sweepable = false;
            report.verdict.reason = "volume " + std::to_string(v.id) + " not meshed: its nodes on " + surface_name(impl.ids, face->second) +
                                    " lie up to " + std::to_string(off) + " off it";
            vm = {};
            break;
          }
        }
      }
      std::vector<double> sj;
      for (const auto& h : vm.hexes) {
        std::array<MeshPoint, 8> corners;
        for (int c = 0; c < 8; ++c) corners[c] = r.mesh.nodes[h[c]];
        sj.push_back(hex_scaled_jacobian(corners));
      }
      const auto q = summarise_quality(sj);
      const auto inverted = std::count_if(sj.begin(), sj.end(), [](double x) { return x <= 0; });
      if (inverted > 0) {
        report.verdict.sweepable = false;
        report.verdict.reason = "volume " + std::to_string(v.id) + " not meshed: " + std::to_string(inverted) +
                                " inverted or degenerate hexes (scaled Jacobian <= 0)";
      }
      if (report.verdict.sweepable) {
        MeshBlock block{v.id, plan.verdict.scheme, {}};
        const int first = int(r.mesh.hexes.size());
        for (const auto& h : vm.hexes) {
          block.hexes.push_back(int(r.mesh.hexes.size()));
          r.mesh.hexes.push_back(h);
        }
        r.scaled_jacobian.insert(r.scaled_jacobian.end(), sj.begin(), sj.end());
        report.hexes = int(q.hexes), report.sj_min = q.min, report.sj_mean = q.mean, report.sj_histogram = q.histogram;
        for (const auto& [surface, list] : vm.sides)
          for (const auto& s : list) sides[surface].push_back({first + s.hex, s.side});
        TopTools_IndexedMapOfShape bounding;
        TopExp::MapShapes(v.solid, TopAbs_FACE, bounding);
        for (int i = 1; i <= bounding.Extent(); ++i) ++surface_volumes[impl.ids.id(EntityKind::Surface, bounding(i))];
        r.mesh.blocks.push_back(std::move(block));
        place_meshed_nodes(v.solid, vm, r.mesh.nodes, shared_edges, intervals, 10 * merger.tolerance());
      } else {
        report.verdict.scheme = "none";
      }
    }
    r.volumes[next] = std::move(report);
  }
  // Hexes under 0.6 smoothed, each node within its surfaces, never lowering the worst round it;
  // then each volume's figures again.
  std::vector<int> poor;
  for (std::size_t h = 0; h < r.mesh.hexes.size(); ++h)
    if (r.scaled_jacobian[h] < kSmoothUnder) poor.push_back(int(h));
  if (!poor.empty() &&
      smooth_hexes(r.mesh.nodes, r.mesh.hexes, node_freedom(impl, r.mesh, sides, poor), kSmoothUnder, r.scaled_jacobian) > 0) {
    for (const auto& block : r.mesh.blocks) {
      std::vector<double> sj;
      for (int h : block.hexes) sj.push_back(r.scaled_jacobian[h]);
      const auto q = summarise_quality(sj);
      for (auto& report : r.volumes)
        if (report.verdict.volume_id == block.volume_id)
          report.sj_min = q.min, report.sj_mean = q.mean, report.sj_histogram = q.histogram;
    }
  }
  r.quality = summarise_quality(r.scaled_jacobian);
  drop_unused_nodes(r.mesh);
  // Conformity: on a surface between two volumes meshed, every hex face must be one of each
  // side's, so each appears twice in the surface's sides (by its sorted nodes). (A side whose
  // quads went to another surface leaves the other side's alone: not conformal either.)
  for (const auto& [surface, volumes] : surface_volumes) {
    if (volumes < 2) continue;
    std::vector<std::array<int, 4>> keys;
    if (const auto list = sides.find(surface); list != sides.end())
      for (const auto& s : list->second) keys.push_back(sorted_key(hex_side_nodes(r.mesh.hexes[s.hex], s.side)));
    std::sort(keys.begin(), keys.end());
    bool conformal = !keys.empty() && keys.size() % 2 == 0;
    for (std::size_t i = 0; conformal && i < keys.size(); i += 2)
      conformal = keys[i] == keys[i + 1] && (i + 2 >= keys.size() || keys[i + 2] != keys[i]);
    if (!conformal) r.nonconformal_surface_ids.push_back(surface);
  }
  r.nonconformal_surfaces = int(r.nonconformal_surface_ids.size());
  for (auto& [surface, list] : sides) r.mesh.side_sets.push_back({surface, std::move(list)});
  r.open_edges = open_boundary_edges(r.mesh);
  // A ring round a hole has as many nodes round it as its outline; when the hole's surface is
  // shared (a pin in it), the other side's count differs: then again without rings.
  if ((r.nonconformal_surfaces > 0 || r.open_edges > 0) && options.rings) {
    MeshOptions without = options;
    without.rings = false;
    MeshResult again = mesh_model(model, without);
    if (again.nonconformal_surfaces + again.open_edges < r.nonconformal_surfaces + r.open_edges) {
      again.seconds = seconds_since(start);
      return again;
    }
  }
  r.seconds = seconds_since(start);
  return r;
}

}  // namespace hexpen::core
