#include "core/medial_object.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Curve2d.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GCPnts_UniformAbscissa.hxx>
#include <GProp_GProps.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <unordered_map>

#include "core/face_normal.hpp"
#include "core/grid_key.hpp"
#include "core/medial_grouping.hpp"
#include "core/medial_voronoi.hpp"
#include "core/model_impl.hpp"
#include "core/on_threads.hpp"
#include "core/pick.hpp"
#include "core/spread_subset.hpp"

namespace hexpen::core {
namespace {

constexpr int kEdgeLabel = 1000000;  // labels of concave curves: kEdgeLabel + curve ID
// Face samples: candidates kCandidates per (kSpread h)^2 of area, thinned to kSpread h apart.
// Measured on the analytic solids' exact counts over random seeds 1-60, and on i07o_m7: 0.9 and 4
// hold every count on every seed with 0.70 times the samples of independent random points at h
// (those missed on one seed in twelve); 1.0 lost one of the cube's flaps on a seed in twelve.
constexpr double kSpread = 0.9;
constexpr double kCandidates = 4;

std::array<double, 3> arr(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

// The outward normal of a face at (u, v).
bool normal_at(const BRepAdaptor_Surface& s, const TopoDS_Face& face, double u, double v, gp_Pnt& p, gp_Dir& n) {
  gp_Vec du, dv;
  s.D1(u, v, p, du, dv);
  const gp_Vec c = du.Crossed(dv);
  if (c.Magnitude() < 1e-12) return false;
  n = gp_Dir(c);
  if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
  return true;
}

// Whether the edge between face1 and face2 is concave (the solid's inside angle there is over
// 180 degrees): face2's outward normal points along face1 away from the edge.
// How the two faces fold at their common edge, at its middle: the second face's normal along the
// direction into the first face from the edge; positive where the edge is concave, negative
// where convex, near 0 where the faces meet smoothly; 0 when it cannot be told.
double fold(const TopoDS_Edge& edge, const TopoDS_Face& f1, const TopoDS_Face& f2) {
  BRepAdaptor_Curve c(edge);
  const double t = (c.FirstParameter() + c.LastParameter()) / 2;
  gp_Pnt p;
  gp_Vec tangent;
  c.D1(t, p, tangent);
  if (tangent.Magnitude() < 1e-12) return 0;
  gp_Dir n[2];
  const TopoDS_Face faces[2] = {f1, f2};
  gp_Pnt2d uv[2];
  for (int i = 0; i < 2; ++i) {
    BRepAdaptor_Curve2d pc(edge, faces[i]);
    uv[i] = pc.Value(t);
    BRepAdaptor_Surface s(faces[i], false);
    gp_Pnt q;
    if (!normal_at(s, faces[i], uv[i].X(), uv[i].Y(), q, n[i])) return 0;
  }
  // Into face1 from the edge: along n1 x T or against it, whichever stays on face1.
  BRepAdaptor_Surface s1(f1, false);
  gp_Vec into = gp_Vec(n[0]).Crossed(tangent).Normalized();
  const double eps = 1e-3 * std::max(1.0, GCPnts_AbscissaPoint::Length(c));
  // The step in UV that moves the point by `into * eps`, approximately.
  gp_Pnt q;
  gp_Vec du, dv;
  s1.D1(uv[0].X(), uv[0].Y(), q, du, dv);
  const double a = du.Dot(du), b = du.Dot(dv), d = dv.Dot(dv), det = a * d - b * b;
  if (std::abs(det) > 1e-18) {
    const gp_Vec w = into * eps;
    const double x = (d * w.Dot(du) - b * w.Dot(dv)) / det, y = (a * w.Dot(dv) - b * w.Dot(du)) / det;
    BRepClass_FaceClassifier inside(f1, gp_Pnt2d(uv[0].X() + x, uv[0].Y() + y), 1e-9);
    if (inside.State() != TopAbs_IN) into.Reverse();
  }
  return gp_Vec(n[1]).Dot(into);
}

// An estimate of the thinnest wall: the nearest pair of facing parallel planes (outward normals
// opposite, each in front of the other), the smallest curved diameter, the box's thinnest side.
double thinnest_wall(const TopoDS_Shape& solid, const Bnd_Box& box) {
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  double t = std::min({x1 - x0, y1 - y0, z1 - z0});
  std::vector<std::pair<gp_Pnt, gp_Dir>> planes;
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face face = TopoDS::Face(ex.Current());
    BRepAdaptor_Surface s(face, false);
    if (const auto n = planar_outward_normal(face)) {
      planes.push_back({s.Plane().Location(), *n});
    } else if (s.GetType() == GeomAbs_Cylinder) {
      t = std::min(t, 2 * s.Cylinder().Radius());
    } else if (s.GetType() == GeomAbs_Sphere) {
      t = std::min(t, 2 * s.Sphere().Radius());
    }
  }
  for (std::size_t i = 0; i < planes.size(); ++i)
    for (std::size_t j = i + 1; j < planes.size(); ++j) {
      const auto& [p, n] = planes[i];
      const auto& [q, m] = planes[j];
      if (n.Dot(m) > -1 + 1e-9) continue;
      const double d = gp_Vec(p, q).Dot(gp_Vec(n.Reversed()));  // q behind p's outside
      if (d > 1e-9) t = std::min(t, d);
    }
  return t;
}

// The smallest radius of curvature of the analytic curved faces (fillets, holes, rods).
double smallest_radius(const TopoDS_Shape& solid) {
  double r = 1e300;
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) {
    BRepAdaptor_Surface s(TopoDS::Face(ex.Current()), false);
    if (s.GetType() == GeomAbs_Cylinder) r = std::min(r, s.Cylinder().Radius());
    if (s.GetType() == GeomAbs_Sphere) r = std::min(r, s.Sphere().Radius());
    if (s.GetType() == GeomAbs_Torus) r = std::min(r, s.Torus().MinorRadius());
  }
  return r;
}

// What each surface that defines a sheet runs along (core/medial_grouping.hpp).
SurfaceRuns surface_runs(const Model& model, const MedialSummary& summary) {
  SurfaceRuns runs;
  const auto& impl = model.impl();
  for (const auto& sheet : summary.sheets)
    for (const auto* e : {&sheet.entity_a, &sheet.entity_b}) {
      if (e->rfind("surface ", 0) != 0 || runs.count(*e)) continue;
      SurfaceRun& run = runs[*e];
      const TopoDS_Shape shape = impl.ids.find(EntityKind::Surface, std::stoi(e->substr(8)), impl.compound());
      if (shape.IsNull()) continue;
      BRepAdaptor_Surface surface(TopoDS::Face(shape), false);
      if (const auto n = planar_outward_normal(TopoDS::Face(shape))) {
        run = {SurfaceRun::Kind::Plane, {n->X(), n->Y(), n->Z()}};
      } else if (surface.GetType() == GeomAbs_Cylinder) {
        const gp_Dir a = surface.Cylinder().Axis().Direction();
        run = {SurfaceRun::Kind::Cylinder, {a.X(), a.Y(), a.Z()}};
      }
    }
  return runs;
}

// The sweep direction of each group: a two-manifold group's from its largest sheet's source
// surface inwards; a non-manifold group's along its N-junction, from the surface at its start to
// the one at its end, which are then its source and target. (A group round a feature has its
// direction from the grouping.)
void orient_sweeps(const Model& model, MedialSummary& summary) {
  for (auto& g : summary.groups) {
    if (g.round_a_feature && g.sweep_direction != std::array<double, 3>{}) continue;
    if (g.kind == "non_manifold") {
      const auto& line = summary.curves[g.n_junctions.front()].polyline;
      if (line.size() < 2) continue;
      gp_Vec d(gp_Pnt(line.front()[0], line.front()[1], line.front()[2]), gp_Pnt(line.back()[0], line.back()[1], line.back()[2]));
      if (d.Magnitude() < 1e-12) continue;
      d.Normalize();
      g.sweep_direction = {d.X(), d.Y(), d.Z()};
      const int from = surface_nearest(model, line.front()).id, to = surface_nearest(model, line.back()).id;
      if (from > 0 && to > 0 && from != to) {
        g.source_faces = {"surface " + std::to_string(from)};
        g.target_faces = {"surface " + std::to_string(to)};
      }
      continue;
    }
    const auto& source = g.source_faces.empty() ? std::string() : g.source_faces.front();
    if (source.rfind("surface ", 0) != 0) continue;
    try {
      const auto n = surface_normal_at(model, std::stoi(source.substr(8)), summary.sheets[g.sheets.front()].centre);
      g.sweep_direction = {-n[0], -n[1], -n[2]};
    } catch (const ModelError&) {
    }
  }
}

}  // namespace

int MedialSummary::flaps() const {
  int n = 0;
  for (const auto& s : sheets) n += s.flap;
  return n;
}

int MedialSummary::trimmed_sheets() const { return int(sheets.size()) - flaps(); }

int MedialCurveInfo::trimmed_valence(const std::vector<MedialSheetInfo>& all) const {
  return int(std::count_if(sheets.begin(), sheets.end(), [&](int s) { return !all[s].flap; }));
}

std::map<int, int> MedialSummary::curves_by_valence() const {
  std::map<int, int> m;
  for (const auto& c : curves) ++m[c.valence];
  return m;
}

MedialSummary medial_object(const Model& model, int volume_id, const MedialOptions& options) {
  const auto& impl = model.impl();
  const auto* volume = impl.find_volume(volume_id);
  if (!volume) throw ModelError("volume " + std::to_string(volume_id) + " does not exist");
  const auto start = std::chrono::steady_clock::now();
  MedialSummary summary;
  summary.volume_id = volume_id;

  // The spacing: an eighth of the thinnest box side, or coarser if the boundary would need too many samples.
  Bnd_Box box;
  BRepBndLib::Add(volume->solid, box);
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  GProp_GProps area_props;
  BRepGProp::SurfaceProperties(volume->solid, area_props);
  const double wall = thinnest_wall(volume->solid, box), radius = smallest_radius(volume->solid);
  const double wanted = std::min(wall / 8, radius / 5);
  double h = options.spacing > 0 ? options.spacing : wanted;
  h = std::max(h, std::sqrt(area_props.Mass() / double(std::max<std::size_t>(options.max_samples, 100))));
  if (h > 1.01 * wanted) {
    char text[240];
    std::snprintf(text, sizeof text,
                  "volume %d sampled every %.3g, coarser than the %.3g its thinnest wall (%.3g) or smallest radius "
                  "(%.3g) needs: features under about %.3g may be missed",
                  volume_id, h, wanted, wall, radius, 8 * h);
    summary.warnings.push_back(text);
  }
  summary.spacing = h;

  // Face samples on the exact surfaces, spread evenly: dense random candidates over a fine
  // triangulation, by area, thinned to points kSpread h apart on each face (`spread_subset`),
  // then evaluated on the surface at their triangles' UVs. Independent random points at spacing
  // h leave holes of nearly 2 h somewhere on a large part (the largest grows as h sqrt(ln n / pi));
  // the even spread has none over kSpread h with 0.7 times the samples, and the Delaunay
  // work goes with the sample count.
  TopoDS_Shape copy = BRepBuilderAPI_Copy(volume->solid, false).Shape();
  BRepMesh_IncrementalMesh mesher(copy, h / 4, false, 0.3, /*isInParallel=*/true);
  const double spread = kSpread * h, candidate_area = spread * spread / kCandidates;
  // The copy shares no shapes with the model but keeps their order: the n-th face of the copy is
  // the n-th face of the volume, whose ID labels the samples.
  std::vector<int> face_ids;
  for (TopExp_Explorer ex(volume->solid, TopAbs_FACE); ex.More(); ex.Next())
    face_ids.push_back(impl.ids.id(EntityKind::Surface, ex.Current()));
  std::vector<TopoDS_Face> copied_faces;
  for (TopExp_Explorer ex(copy, TopAbs_FACE); ex.More(); ex.Next()) copied_faces.push_back(TopoDS::Face(ex.Current()));
  // Faces shared out among the threads, each thread taking the largest face left (by triangles),
  // each face with its own random numbers (seeded by the run's seed and the face's index), their
  // samples joined in the faces' order: the same samples however many threads drew them.
  std::vector<std::size_t> queue(copied_faces.size());
  std::iota(queue.begin(), queue.end(), std::size_t(0));
  auto triangles = [&](std::size_t f) {
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(copied_faces[f], loc);
    return tri.IsNull() ? 0 : tri->NbTriangles();
  };
  std::vector<int> size_of(queue.size());
  for (std::size_t f = 0; f < queue.size(); ++f) size_of[f] = triangles(f);
  std::stable_sort(queue.begin(), queue.end(), [&](std::size_t a, std::size_t b) { return size_of[a] > size_of[b]; });
  std::atomic<std::size_t> next{0};
  std::vector<std::vector<BoundarySample>> samples_of_face(copied_faces.size());
  auto sample_faces = [&] {
    for (std::size_t taken; (taken = next++) < queue.size();) {
      const std::size_t face_index = queue[taken];
      const TopoDS_Face& face = copied_faces[face_index];
      const int label = face_index < face_ids.size() ? face_ids[face_index] : 0;
      TopLoc_Location loc;
      const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
      if (tri.IsNull() || !tri->HasUVNodes()) continue;
      std::seed_seq seeds{options.seed, unsigned(face_index)};
      std::mt19937 rng(seeds);
      std::uniform_real_distribution<double> unit(0, 1);
      const gp_Trsf to_model = loc.Transformation();
      std::vector<std::array<double, 3>> candidates;
      std::vector<gp_Pnt2d> candidate_uv;
      for (int t = 1; t <= tri->NbTriangles(); ++t) {
        int i1, i2, i3;
        tri->Triangle(t).Get(i1, i2, i3);
        const gp_Pnt a = tri->Node(i1).Transformed(to_model), b = tri->Node(i2).Transformed(to_model),
                     c = tri->Node(i3).Transformed(to_model);
        const double area = gp_Vec(a, b).Crossed(gp_Vec(a, c)).Magnitude() / 2;
        const int count = int(area / candidate_area + unit(rng));
        const gp_Pnt2d ua = tri->UVNode(i1), ub = tri->UVNode(i2), uc = tri->UVNode(i3);
        for (int k = 0; k < count; ++k) {
          double r1 = std::sqrt(unit(rng)), r2 = unit(rng);
          const double wa = 1 - r1, wb = r1 * (1 - r2), wc = r1 * r2;
          candidates.push_back(arr(wa * a.XYZ() + wb * b.XYZ() + wc * c.XYZ()));
          candidate_uv.push_back(gp_Pnt2d(wa * ua.X() + wb * ub.X() + wc * uc.X(), wa * ua.Y() + wb * ub.Y() + wc * uc.Y()));
        }
      }
      BRepAdaptor_Surface surface(face, false);
      for (std::size_t k : spread_subset(candidates, spread)) {
        gp_Pnt p;
        gp_Dir n;
        if (normal_at(surface, face, candidate_uv[k].X(), candidate_uv[k].Y(), p, n))
          samples_of_face[face_index].push_back({arr(p.XYZ()), {n.X(), n.Y(), n.Z()}, label, false});
      }
    }
  };
  on_threads(thread_parts(options.threads), [&](unsigned) { sample_faces(); });
  std::vector<BoundarySample> samples;
  for (const auto& list : samples_of_face) samples.insert(samples.end(), list.begin(), list.end());
  // Concave curves: their own samples at h/2, and the face samples near them relabelled to them.
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(volume->solid, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  TopTools_IndexedDataMapOfShapeListOfShape end_faces;  // vertex -> the faces round it
  TopExp::MapShapesAndAncestors(volume->solid, TopAbs_VERTEX, TopAbs_FACE, end_faces);
  std::map<int, std::vector<int>> faces_of_edge;
  std::set<std::pair<int, int>> meeting_at_boundary;
  std::vector<std::pair<int, std::vector<gp_Pnt>>> concave_edges;
  for (int i = 1; i <= edge_faces.Extent(); ++i) {
    const TopoDS_Edge edge = TopoDS::Edge(edge_faces.FindKey(i));
    if (BRep_Tool::Degenerated(edge)) continue;
    std::vector<TopoDS_Face> faces;
    for (const auto& f : edge_faces(i))
      if (std::none_of(faces.begin(), faces.end(), [&](const TopoDS_Face& g) { return g.IsSame(f); })) faces.push_back(TopoDS::Face(f));
    if (faces.size() != 2) continue;
    const double folded = fold(edge, faces[0], faces[1]);
    if (folded < -1e-3) {  // convex, not merely smooth: the sheet between them is a flap
      meeting_at_boundary.insert(std::minmax(impl.ids.id(EntityKind::Surface, faces[0]), impl.ids.id(EntityKind::Surface, faces[1])));
      continue;
    }
    if (folded <= 1e-6) continue;
    const int label = kEdgeLabel + impl.ids.id(EntityKind::Curve, edge);
    faces_of_edge[label] = {impl.ids.id(EntityKind::Surface, faces[0]), impl.ids.id(EntityKind::Surface, faces[1])};
    BRepAdaptor_Curve c(edge);
    const int n = std::max(2, int(GCPnts_AbscissaPoint::Length(c) / (h / 2)) + 1);
    GCPnts_UniformAbscissa ua(c, n);
    std::vector<gp_Pnt> pts;
    for (int k = 1; ua.IsDone() && k <= ua.NbPoints(); ++k) {
      pts.push_back(c.Value(ua.Parameter(k)));
      samples.push_back({arr(pts.back().XYZ()), {0, 0, 0}, label, true});
    }
    concave_edges.push_back({label, pts});
    // A concave curve's sheet with a face it ends on (an end cap, not one of its own two faces)
    // shrinks to that end: a flap, however coarsely the balls near the end are sampled.
    for (const TopoDS_Vertex& end : {TopExp::FirstVertex(edge), TopExp::LastVertex(edge)})
      if (!end.IsNull() && end_faces.Contains(end))
        for (const TopoDS_Shape& f : end_faces.FindFromKey(end)) {
          const int id = impl.ids.id(EntityKind::Surface, f);
          if (id != faces_of_edge[label][0] && id != faces_of_edge[label][1]) meeting_at_boundary.insert(std::minmax(id, label));
        }
  }
  // A face sample within h/2 of a concave curve's sample beside its face takes the curve's label
  // (the first such curve in their order), the curves' samples found through a grid of h/2 cells.
  std::unordered_map<std::uint64_t, std::vector<std::pair<int, gp_Pnt>>> curve_samples;  // by cell: (curve, point)
  for (int k = 0; k < int(concave_edges.size()); ++k)
    for (const auto& q : concave_edges[k].second) curve_samples[grid_key(arr(q.XYZ()), h / 2)].push_back({k, q});
  for (auto& s : samples) {
    if (s.on_edge) continue;
    const gp_Pnt p(s.point[0], s.point[1], s.point[2]);
    int first = int(concave_edges.size());
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = curve_samples.find(grid_key(s.point, h / 2, dx, dy, dz));
          if (it == curve_samples.end()) continue;
          for (const auto& [k, q] : it->second) {
            if (k >= first || p.Distance(q) >= h / 2) continue;
            const auto& faces = faces_of_edge.at(concave_edges[k].first);
            if (std::find(faces.begin(), faces.end(), s.label) != faces.end()) first = k;
          }
        }
    if (first < int(concave_edges.size())) s.label = concave_edges[first].first;
  }
  summary.samples = samples.size();
  const auto sampled = std::chrono::steady_clock::now();
  summary.seconds_sampling = std::chrono::duration<double>(sampled - start).count();

  const MedialResult mo = medial_from_samples(samples, faces_of_edge, meeting_at_boundary, h, options.threads);
  auto entity = [](int label) {
    return label >= kEdgeLabel ? "curve " + std::to_string(label - kEdgeLabel) : "surface " + std::to_string(label);
  };
  for (const auto& s : mo.sheets)
    summary.sheets.push_back(
        {entity(s.label_a), entity(s.label_b), s.area, s.min_radius, s.max_radius, s.centre, s.flap, 0, s.triangles});
  for (const auto& c : mo.curves) {
    MedialCurveInfo info{{}, c.valence, c.sheets, c.length, c.polyline, c.touching};
    for (int l : c.labels) info.entities.push_back(entity(l));
    summary.curves.push_back(info);
  }
  summary.vertices = int(mo.vertices.size());
  for (const auto& v : mo.vertices)
    if (v.labels.size() >= 5) {
      MedialDegeneracy d{"vertex", {}, v.point};
      for (int l : v.labels) d.entities.push_back(entity(l));
      summary.degenerate.push_back(d);
    }
  if (summary.trimmed_sheets() == 0 && !summary.sheets.empty()) summary.degenerate.push_back({"no_trimmed_sheet", {}, {}});
  const auto computed = std::chrono::steady_clock::now();
  summary.seconds_medial = std::chrono::duration<double>(computed - sampled).count();
  group_medial_sheets(summary, surface_runs(model, summary));
  orient_sweeps(model, summary);
  for (auto& g : summary.groups) g.linking_faces = linking_faces(summary, g);
  summary.seconds_grouping = std::chrono::duration<double>(std::chrono::steady_clock::now() - computed).count();
  return summary;
}

}  // namespace hexpen::core
