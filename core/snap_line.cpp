#include "core/snap_line.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Lin.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/model_impl.hpp"

namespace hexpen::core {
namespace {

struct Candidate {
  std::string name;
  int curve = 0;
  gp_Lin line;
};

gp_Pnt pnt(const std::array<double, 3>& p) { return gp_Pnt(p[0], p[1], p[2]); }

// The average distance of the drawn segment from a candidate's line, over five points along it.
double average_distance(const gp_Pnt& a, const gp_Pnt& b, const gp_Lin& line) {
  double sum = 0;
  for (int k = 0; k <= 4; ++k) sum += line.Distance(gp_Pnt(a.XYZ() + (b.XYZ() - a.XYZ()) * (k / 4.0)));
  return sum / 5;
}

}  // namespace

LineSnap snap_line(const Model& model, int surface_id, int volume_id, const std::array<double, 3>& a,
                   const std::array<double, 3>& b, const SnapTolerances& tol, bool align,
                   const std::vector<SnapCandidate>& extra, const SnapIndex* index) {
  const auto& impl = model.impl();
  const TopoDS_Shape face = impl.ids.find(EntityKind::Surface, surface_id, impl.compound());
  if (face.IsNull()) throw ModelError("surface " + std::to_string(surface_id) + " does not exist");
  const gp_Pnt pa = pnt(a), pb = pnt(b);
  if (pa.Distance(pb) < 1e-9) throw ModelError("the line has no length");
  gp_Pnt mid((pa.XYZ() + pb.XYZ()) / 2);
  const gp_Dir drawn(gp_Vec(pa, pb));
  gp_Dir dir = drawn;
  LineSnap snap;
  snap.alignment = "none";
  BRepAdaptor_Surface surface(TopoDS::Face(face), false);
  std::vector<std::pair<int, gp_Pnt>> vertices;  // vertex snap candidates (from the index)
  if (align && surface.GetType() == GeomAbs_Plane) {
    const gp_Dir normal = surface.Plane().Axis().Direction();
    std::vector<Candidate> candidates;
    if (index) {
      // The straight curves near the stroke that lie in the surface's plane: the surface's own,
      // and those of coplanar neighbours (the other side of an earlier cut).
      const gp_Pln plane = surface.Plane();
      const double in_plane = 1e-4 * pa.Distance(pb);
      const double margin = std::max({tol.overlap, tol.offset, tol.vertex});
      for (const SnapCurve* c : index->near({a, b}, margin)) {
        if (plane.Distance(pnt(c->a)) > in_plane || plane.Distance(pnt(c->b)) > in_plane) continue;
        vertices.push_back({c->vertex_a, pnt(c->a)});
        vertices.push_back({c->vertex_b, pnt(c->b)});
        if (c->kind == SnapCurve::Kind::Line && pnt(c->a).Distance(pnt(c->b)) > 1e-9)
          candidates.push_back({"curve " + std::to_string(c->id), c->id, gp_Lin(pnt(c->a), gp_Vec(pnt(c->a), pnt(c->b)))});
      }
    } else {
      for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
        BRepAdaptor_Curve c(TopoDS::Edge(ex.Current()));
        if (c.GetType() != GeomAbs_Line) continue;
        const int id = impl.ids.id(EntityKind::Curve, ex.Current());
        candidates.push_back({"curve " + std::to_string(id), id, c.Line()});
      }
    }
    for (const auto& e : extra)
      if (pnt(e.a).Distance(pnt(e.b)) > 1e-9) candidates.push_back({e.name, 0, gp_Lin(pnt(e.a), gp_Vec(pnt(e.a), pnt(e.b)))});

    // Parallel first, the nearest of the candidates within the angle; else perpendicular.
    const Candidate* best = nullptr;
    double best_distance = 0;
    for (const auto& c : candidates) {
      const double angle = drawn.Angle(c.line.Direction()) * 180 / M_PI;  // 0..180
      const double parallel = std::min(angle, 180 - angle);
      if (parallel > tol.max_angle_deg) continue;
      const double d = average_distance(pa, pb, c.line);
      if (!best || d < best_distance) best = &c, best_distance = d, snap.angle_deg = parallel;
    }
    if (best) {
      const gp_Dir e = best->line.Direction();
      dir = e.Dot(drawn) > 0 ? e : e.Reversed();
      snap.curve = best->curve, snap.candidate = best->name, snap.distance = best_distance;
      if (best_distance < tol.overlap) {
        snap.alignment = "overlap";  // on the candidate itself
        const gp_Vec along(e);
        mid = best->line.Location().Translated(along * gp_Vec(best->line.Location(), mid).Dot(along));
      } else {
        snap.alignment = best_distance < tol.offset ? "offset" : "parallel";
      }
    } else {
      double best_perpendicular = tol.max_angle_deg;
      for (const auto& c : candidates) {
        const double off = std::abs(90 - drawn.Angle(c.line.Direction()) * 180 / M_PI);
        if (off >= best_perpendicular) continue;
        gp_Dir across = normal.Crossed(c.line.Direction());
        if (across.Dot(gp_Vec(pa, pb)) < 0) across.Reverse();
        best_perpendicular = off, dir = across;
        snap.curve = c.curve, snap.candidate = c.name, snap.alignment = "perpendicular", snap.angle_deg = off;
      }
    }
  }
  // Through the surface's vertex nearest an end, when one is near enough.
  if (align && tol.vertex > 0 && snap.alignment != "overlap") {  // laid on a curve, it stays there
    if (!index) {
      for (TopExp_Explorer ex(face, TopAbs_VERTEX); ex.More(); ex.Next())
        vertices.push_back({impl.ids.id(EntityKind::Vertex, ex.Current()), BRep_Tool::Pnt(TopoDS::Vertex(ex.Current()))});
    } else if (surface.GetType() != GeomAbs_Plane) {  // not gathered above: the ends of the curves near it
      for (const SnapCurve* c : index->near({a, b}, tol.vertex))
        vertices.push_back({c->vertex_a, pnt(c->a)}), vertices.push_back({c->vertex_b, pnt(c->b)});
    }
    double nearest = tol.vertex;
    for (const auto& [id, v] : vertices) {
      for (const gp_Pnt& end : {pa, pb})
        if (const double d = v.Distance(end); d < nearest) {
          nearest = d, snap.vertex = id;
          // The line keeps its direction and moves through v: its midpoint goes to v's foot.
          const gp_Vec along(dir);
          mid = v.Translated(along * gp_Vec(v, mid).Dot(along));
        }
    }
  }
  // Extended past the volume's box on both sides of the midpoint.
  double reach = pa.Distance(pb);
  Bnd_Box box;
  if (const auto cached = index ? index->volume_box(volume_id) : std::nullopt)
    box.Update((*cached)[0], (*cached)[1], (*cached)[2], (*cached)[3], (*cached)[4], (*cached)[5]);
  else if (const auto* v = impl.find_volume(volume_id))
    BRepBndLib::Add(v->solid, box);
  if (!box.IsVoid()) reach = std::sqrt(box.SquareExtent()) + mid.Distance(gp_Pnt((box.CornerMin().XYZ() + box.CornerMax().XYZ()) / 2));
  const gp_Pnt ea = mid.Translated(gp_Vec(dir) * -reach), eb = mid.Translated(gp_Vec(dir) * reach);
  snap.a = {ea.X(), ea.Y(), ea.Z()}, snap.b = {eb.X(), eb.Y(), eb.Z()};
  char text[200];
  const char* name = snap.candidate.c_str();
  if (snap.alignment == "overlap")
    std::snprintf(text, sizeof text, "line laid on %s (%.3g from it, %.2f degrees off)", name, snap.distance, snap.angle_deg);
  else if (snap.alignment == "offset")
    std::snprintf(text, sizeof text, "line made parallel to %s, offset %.3g from it (%.2f degrees off)", name,
                  snap.distance, snap.angle_deg);
  else if (snap.alignment != "none")
    std::snprintf(text, sizeof text, "line made %s to %s (%.2f degrees off)", snap.alignment.c_str(), name, snap.angle_deg);
  else
    std::snprintf(text, sizeof text, "line kept as drawn");
  snap.decision = text;
  if (snap.vertex) snap.decision += ", through vertex " + std::to_string(snap.vertex);
  snap.decision += ", extended through volume " + std::to_string(volume_id);
  return snap;
}

}  // namespace hexpen::core
