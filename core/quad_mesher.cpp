#include "core/quad_mesher.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GCPnts_UniformAbscissa.hxx>
#include <Precision.hxx>
#include <ShapeAnalysis_Curve.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Vertex.hxx>
#include <gp_Vec.hxx>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/gmsh_runtime.hpp"
#include "core/model.hpp"

namespace hexpen::core {

gp_Pnt edge_midpoint(const TopoDS_Edge& e) {
  BRepAdaptor_Curve c(e);
  return c.Value((c.FirstParameter() + c.LastParameter()) / 2);
}

namespace {

constexpr double kMaxTurnPerInterval = M_PI / 6;  // 30 degrees: 12 intervals round a hole

// The point halfway along `edge` (by arc length) between two points on it; on a closed edge, along
// the shorter way round.
MeshPoint midpoint_along(const TopoDS_Edge& edge, const MeshPoint& a, const MeshPoint& b) {
  BRepAdaptor_Curve c(edge);
  ShapeAnalysis_Curve project;
  gp_Pnt on;
  double ua = 0, ub = 0;
  project.Project(c, gp_Pnt(a[0], a[1], a[2]), Precision::Confusion(), on, ua);
  project.Project(c, gp_Pnt(b[0], b[1], b[2]), Precision::Confusion(), on, ub);
  if (ua > ub) std::swap(ua, ub);
  const double inside = GCPnts_AbscissaPoint::Length(c, ua, ub);
  double from = ua, half = inside / 2;
  if (TopExp::FirstVertex(edge).IsSame(TopExp::LastVertex(edge))) {
    const double after = GCPnts_AbscissaPoint::Length(c, ub, c.LastParameter());
    const double outside = after + GCPnts_AbscissaPoint::Length(c, c.FirstParameter(), ua);
    if (outside < inside) {
      half = outside / 2, from = ub;
      if (half > after) half -= after, from = c.FirstParameter();
    }
  }
  GCPnts_AbscissaPoint mid(c, half, from);
  if (!mid.IsDone()) return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
  const gp_Pnt p = c.Value(mid.Parameter());
  return {p.X(), p.Y(), p.Z()};
}

// Splits every quad into four and every triangle into three quads through its edge midpoints
// and centre (boundary midpoints on their edge): all new nodes but the triangles' centres are
// regular.
void subdivide_into_quads(QuadMesh& mesh, const std::vector<std::vector<int>>& cells) {
  std::map<std::pair<int, int>, int> midpoint;
  for (const auto& seg : mesh.boundary) {
    midpoint[std::minmax(seg.a, seg.b)] = int(mesh.nodes.size());
    mesh.nodes.push_back(midpoint_along(seg.edge, mesh.nodes[seg.a], mesh.nodes[seg.b]));
  }
  auto mid = [&](int a, int b) {
    auto [it, inserted] = midpoint.try_emplace(std::minmax(a, b), int(mesh.nodes.size()));
    if (inserted) {
      const auto &p = mesh.nodes[a], &q = mesh.nodes[b];
      mesh.nodes.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
    }
    return it->second;
  };
  for (const auto& c : cells) {
    const int k = int(c.size());
    MeshPoint centre{0, 0, 0};
    for (int n : c)
      for (int x = 0; x < 3; ++x) centre[x] += mesh.nodes[n][x] / k;
    const int o = int(mesh.nodes.size());
    mesh.nodes.push_back(centre);
    for (int i = 0; i < k; ++i)
      mesh.quads.push_back({c[i], mid(c[i], c[(i + 1) % k]), o, mid(c[(i + k - 1) % k], c[i])});
  }
  std::vector<QuadMesh::Segment> halves;
  for (const auto& seg : mesh.boundary) {
    const int m = midpoint.at(std::minmax(seg.a, seg.b));
    halves.push_back({seg.a, m, seg.edge});
    halves.push_back({m, seg.b, seg.edge});
  }
  mesh.boundary = std::move(halves);
}

// A Blossom quad with two boundary sides meeting at a node where the boundary runs on smoothly
// splits into a quad with a flat corner there (mal_tige: 0.17). Geometrically a triangle with that
// node on a side, it is cut into two triangles along the diagonal from that node, so the node gets
// an inner edge and its split quads square corners (mal_tige 0.823 / 0.939 at full size -> 0.748 /
// 0.970 split).
void cut_flat_cornered_quads(const std::vector<MeshPoint>& nodes, const std::vector<QuadMesh::Segment>& boundary,
                             std::vector<std::vector<int>>& cells) {
  std::set<std::pair<int, int>> on_boundary;
  for (const auto& seg : boundary) on_boundary.insert(std::minmax(seg.a, seg.b));
  auto outside = [&](int a, int b) { return on_boundary.count(std::minmax(a, b)) > 0; };
  auto vec = [&](int a, int b) {
    return gp_Vec(nodes[b][0] - nodes[a][0], nodes[b][1] - nodes[a][1], nodes[b][2] - nodes[a][2]);
  };
  auto turn = [&](int a, int b, int c) { return vec(a, b).Crossed(vec(b, c)); };
  const std::size_t count = cells.size();
  for (std::size_t t = 0; t < count; ++t) {
    if (cells[t].size() != 4) continue;
    for (int i = 0; i < 4; ++i) {
      const auto q = cells[t];
      const int a = q[(i + 3) % 4], b = q[i], c = q[(i + 1) % 4], d = q[(i + 2) % 4];
      if (!outside(a, b) || !outside(b, c)) continue;
      const gp_Vec in = vec(a, b), out = vec(b, c);
      if (in.Dot(out) < std::cos(M_PI / 4) * in.Magnitude() * out.Magnitude()) continue;  // a true corner
      // Both halves must turn as the quad does (its turn at the opposite corner, D).
      const gp_Vec facing = turn(c, d, a);
      if (turn(a, b, d).Dot(facing) <= 0 || turn(b, c, d).Dot(facing) <= 0) continue;
      cells[t] = {a, b, d};
      cells.push_back({b, c, d});
      break;
    }
  }
}

// Gmsh spaces each curve's nodes evenly; where the model placed them otherwise
// (Intervals::nodes: a sweep carried a neighbour's nodes there), the mesh's nodes along the curve
// are moved onto those, in order from its first vertex (the face's smoothing then follows; the
// demo's block cut thin beside its y hole: the hole's paved end against the placed rows of the
// block beside it, 2 nonconformal surfaces). A closed curve, or one whose nodes do not run in
// one line of as many segments, keeps Gmsh's.
void move_onto_placed_nodes(QuadMesh& mesh, const Intervals& intervals) {
  // Curve by curve in the boundary's order, not the edges' addresses': a vertex's node is on two
  // curves, and the last one moved places it (the same point to the last bit or two).
  std::map<const TopoDS_TShape*, std::size_t> slot;
  std::vector<std::vector<const QuadMesh::Segment*>> on_edge;
  for (const auto& seg : mesh.boundary) {
    const auto [it, fresh] = slot.try_emplace(seg.edge.TShape().get(), on_edge.size());
    if (fresh) on_edge.emplace_back();
    on_edge[it->second].push_back(&seg);
  }
  for (const auto& segments : on_edge) {
    const TopoDS_Edge& edge = segments.front()->edge;
    const auto* placed = intervals.nodes(edge);
    if (!placed || segments.size() + 1 != placed->size() || TopExp::FirstVertex(edge).IsSame(TopExp::LastVertex(edge))) continue;
    std::map<int, std::vector<int>> along;
    for (const auto* s : segments) along[s->a].push_back(s->b), along[s->b].push_back(s->a);
    const gp_Pnt first = BRep_Tool::Pnt(TopExp::FirstVertex(edge));
    int at = -1;
    double nearest = std::numeric_limits<double>::max();
    for (const auto& [node, next] : along) {
      const auto& p = mesh.nodes[node];
      if (const double d = first.Distance(gp_Pnt(p[0], p[1], p[2])); next.size() == 1 && d < nearest) nearest = d, at = node;
    }
    if (at < 0) continue;
    std::vector<int> line{at};
    for (int previous = -1; line.size() < placed->size();) {
      int step = -1;
      for (int n : along[line.back()])
        if (n != previous) step = n;
      if (step < 0) break;
      previous = line.back();
      line.push_back(step);
    }
    if (line.size() != placed->size()) continue;
    for (std::size_t k = 0; k < line.size(); ++k) mesh.nodes[line[k]] = {(*placed)[k].X(), (*placed)[k].Y(), (*placed)[k].Z()};
  }
}

}  // namespace

int edge_intervals(double length, double size) {
  if (!(size > 0) || !std::isfinite(length)) return 2;
  return 2 * std::max(1, int(std::lround(length / (2 * size))));
}

int edge_intervals(const TopoDS_Edge& edge, double size) {
  BRepAdaptor_Curve c(edge);
  const int by_length = edge_intervals(GCPnts_AbscissaPoint::Length(c), size);
  // The tangent's turning, summed over 32 steps (exact for a circle's arc up to its chords).
  double turning = 0;
  gp_Pnt p;
  gp_Vec previous, tangent;
  const double u0 = c.FirstParameter(), u1 = c.LastParameter();
  for (int i = 0; i <= 32; ++i) {
    c.D1(u0 + (u1 - u0) * i / 32, p, tangent);
    if (i > 0 && previous.Magnitude() > 0 && tangent.Magnitude() > 0) turning += previous.Angle(tangent);
    previous = tangent;
  }
  const int by_turning = 2 * int(std::ceil(turning / kMaxTurnPerInterval / 2 - 1e-9));
  return std::max(by_length, by_turning);
}

std::vector<gp_Pnt> edge_points(const TopoDS_Edge& e, int intervals, const TopoDS_Vertex& from) {
  BRepAdaptor_Curve c(e);
  GCPnts_UniformAbscissa ua(c, intervals + 1, c.FirstParameter(), c.LastParameter());
  std::vector<gp_Pnt> pts;
  for (int i = 1; i <= ua.NbPoints(); ++i) pts.push_back(c.Value(ua.Parameter(i)));
  if (pts.size() != std::size_t(intervals + 1)) return {};
  if (BRep_Tool::Pnt(from).Distance(pts.front()) > BRep_Tool::Pnt(from).Distance(pts.back()))
    std::reverse(pts.begin(), pts.end());
  return pts;
}

std::vector<bool> boundary_nodes(const QuadMesh& m) {
  std::vector<bool> on(m.nodes.size(), false);
  for (const auto& seg : m.boundary) on[seg.a] = on[seg.b] = true;
  return on;
}

std::vector<gp_Pnt> edge_nodes(const TopoDS_Edge& e, const Intervals& intervals, const TopoDS_Vertex& from) {
  const auto* placed = intervals.nodes(e);
  if (!placed || int(placed->size()) != intervals.of(e) + 1) return edge_points(e, intervals.of(e), from);
  std::vector<gp_Pnt> nodes = *placed;
  if (BRep_Tool::Pnt(from).Distance(nodes.front()) > BRep_Tool::Pnt(from).Distance(nodes.back())) std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

std::optional<WireNodes> wire_nodes(const TopoDS_Wire& wire, const TopoDS_Face& face, const Intervals& intervals) {
  WireNodes nodes;
  for (BRepTools_WireExplorer w(wire, face); w.More(); w.Next()) {
    const auto points = edge_nodes(w.Current(), intervals, w.CurrentVertex());
    if (points.size() < 2) return std::nullopt;
    nodes.points.insert(nodes.points.end(), points.begin(), points.end() - 1);
    nodes.edges.insert(nodes.edges.end(), points.size() - 1, w.Current());
  }
  return nodes;
}

QuadMesh quad_mesh_face(const TopoDS_Face& face, const Intervals& intervals, const std::string& face_name, Halving halving,
                        Triangulation triangulation) {
  const double size = intervals.size();
  const auto lock = lock_gmsh();
  gmsh_api::clear();
  gmsh_api::model::add("face");
  QuadMesh result;
  // Halving needs every closed curve left with a polygon, three segments; an open one keeps
  // two unless the last resort allows one.
  bool subdivide = halving != Halving::never;
  const int open_least = halving == Halving::even_to_one ? 1 : 2;
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More() && subdivide; ex.Next()) {
    const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
    if (BRep_Tool::Degenerated(e)) continue;
    const bool closed = TopExp::FirstVertex(e).IsSame(TopExp::LastVertex(e));
    subdivide = intervals.of(e) / 2 >= (closed ? 3 : open_least);
  }
  const int coarse = subdivide ? 2 : 1;
  result.subdivided = subdivide;
  try {
    gmsh_api::vectorpair imported;
    TopoDS_Shape shape = face;
    gmsh_api::model::occ::importShapesNativePointer(&shape, imported, false);
    gmsh_api::model::occ::synchronize();
    gmsh_api::vectorpair curves;
    gmsh_api::model::getEntities(curves, 1);
    // Gmsh's curves back to the face's edges, by midpoint.
    std::vector<TopoDS_Edge> edges;
    for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next())
      if (!BRep_Tool::Degenerated(TopoDS::Edge(ex.Current()))) edges.push_back(TopoDS::Edge(ex.Current()));
    std::map<int, TopoDS_Edge> edge_of_curve;
    for (const auto& [dim, tag] : curves) {
      std::vector<double> lo, hi, xyz;
      gmsh_api::model::getParametrizationBounds(1, tag, lo, hi);
      gmsh_api::model::getValue(1, tag, {(lo[0] + hi[0]) / 2}, xyz);
      const gp_Pnt mid(xyz[0], xyz[1], xyz[2]);
      double best = std::numeric_limits<double>::max();
      for (const auto& e : edges)
        if (double d = edge_midpoint(e).Distance(mid); d < best) best = d, edge_of_curve[tag] = e;
      gmsh_api::model::mesh::setTransfiniteCurve(tag, intervals.of(edge_of_curve[tag]) / coarse + 1);
    }
    gmsh_api::option::setNumber("Mesh.MeshSizeMax", coarse * size);
    gmsh_api::option::setNumber("Mesh.MeshSizeMin", coarse * size / 4);
    gmsh_api::option::setNumber("Mesh.RecombineAll", 1);
    gmsh_api::option::setNumber("Mesh.RecombinationAlgorithm", 1);  // Blossom
    // Laplacian passes over the quads: 5 lift the demo's worst hex from 0.59 to 0.69 and its
    // mean from 0.914 to 0.919; more change nothing.
    gmsh_api::option::setNumber("Mesh.Smoothing", 5);
    // The triangulation asked for first; where Blossom leaves triangles in its mesh (a flange of
    // i01o_m1 with nine holes, coarsely: 4), the other, then MeshAdapt. (Gmsh 4.8's frontal mesh
    // for quads, 8, crashes in its cross field on every face tried; its packing of
    // parallelograms, 9, orders its front by pointer, so meshes the same face differently from
    // one call to the next.)
    const bool frontal = triangulation == Triangulation::frontal_delaunay;
    for (int algorithm : {frontal ? 6 : 5, frontal ? 5 : 6, 1}) {
      gmsh_api::option::setNumber("Mesh.Algorithm", algorithm);
      gmsh_api::model::mesh::generate(2);
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> elements, element_nodes;
      gmsh_api::model::mesh::getElements(types, elements, element_nodes, 2);
      if (coarse == 2 || std::all_of(types.begin(), types.end(), [](int t) { return t == 3; })) break;
      if (algorithm != 1) gmsh_api::model::mesh::clear();
    }

    std::vector<std::size_t> tags;
    std::vector<double> coords, params;
    gmsh_api::model::mesh::getNodes(tags, coords, params, -1, -1, true, false);
    // With the boundary included, Gmsh lists a curve's nodes once for the curve and again for
    // the face, the second time in an order that changes from run to run (it follows addresses:
    // with ASLR off the runs agree). Each node is taken at its first listing; taken at its last,
    // as before, the written mesh was numbered differently from one run to the next, and the
    // first copies were left over, unused.
    std::map<std::size_t, int> index;
    for (std::size_t i = 0; i < tags.size(); ++i)
      if (index.try_emplace(tags[i], int(result.nodes.size())).second) result.nodes.push_back({coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]});
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elements, nodes;
    gmsh_api::model::mesh::getElements(types, elements, nodes, 2);
    std::vector<std::vector<int>> cells;
    for (std::size_t t = 0; t < types.size(); ++t) {
      const int corners = types[t] == 3 ? 4 : types[t] == 2 && coarse == 2 ? 3 : 0;
      if (corners == 0) throw ModelError(face_name + ": Gmsh left " + std::to_string(elements[t].size()) + " non-quad elements");
      for (std::size_t i = 0; i + corners - 1 < nodes[t].size(); i += corners) {
        cells.emplace_back();
        for (int c = 0; c < corners; ++c) cells.back().push_back(index.at(nodes[t][i + c]));
      }
    }
    for (const auto& [dim, tag] : curves) {
      std::vector<int> ctypes;
      std::vector<std::vector<std::size_t>> celements, cnodes;
      gmsh_api::model::mesh::getElements(ctypes, celements, cnodes, 1, tag);
      for (std::size_t t = 0; t < ctypes.size(); ++t)
        for (std::size_t i = 0; i + 1 < cnodes[t].size(); i += 2)
          result.boundary.push_back({index.at(cnodes[t][i]), index.at(cnodes[t][i + 1]), edge_of_curve[tag]});
    }
    if (coarse == 2) {
      cut_flat_cornered_quads(result.nodes, result.boundary, cells);
      subdivide_into_quads(result, cells);
    } else {
      for (const auto& c : cells) result.quads.push_back({c[0], c[1], c[2], c[3]});
    }
  } catch (const ModelError&) {
    gmsh_api::clear();
    throw;
  } catch (const std::exception& e) {
    gmsh_api::clear();
    throw ModelError(face_name + ": Gmsh could not mesh it: " + e.what());
  }
  gmsh_api::clear();
  if (result.quads.empty()) throw ModelError(face_name + ": Gmsh made no quads");
  move_onto_placed_nodes(result, intervals);
  return result;
}

}  // namespace hexpen::core
