#include "core/snap_line.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <cmath>
#include <cstdio>

#include "core/model_impl.hpp"

namespace hexpen::core {

LineSnap snap_line(const Model& model, int surface_id, int volume_id, const std::array<double, 3>& a,
                   const std::array<double, 3>& b, double max_angle_deg, bool align) {
  const auto& impl = model.impl();
  const TopoDS_Shape face = impl.ids.find(EntityKind::Surface, surface_id, impl.compound());
  if (face.IsNull()) throw ModelError("surface " + std::to_string(surface_id) + " does not exist");
  const gp_Pnt pa(a[0], a[1], a[2]), pb(b[0], b[1], b[2]);
  if (pa.Distance(pb) < 1e-9) throw ModelError("the line has no length");
  const gp_Pnt mid((pa.XYZ() + pb.XYZ()) / 2);
  const gp_Dir drawn(gp_Vec(pa, pb));
  gp_Dir dir = drawn;
  LineSnap snap;
  snap.alignment = "none";
  BRepAdaptor_Surface surface(TopoDS::Face(face), false);
  if (align && surface.GetType() == GeomAbs_Plane) {
    const gp_Dir normal = surface.Plane().Axis().Direction();
    double best = max_angle_deg;
    for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
      BRepAdaptor_Curve c(TopoDS::Edge(ex.Current()));
      if (c.GetType() != GeomAbs_Line) continue;
      const gp_Dir e = c.Line().Direction();
      const double angle = drawn.Angle(e) * 180 / M_PI;               // 0..180
      const double parallel = std::min(angle, 180 - angle);           // off parallel
      const double perpendicular = std::abs(90 - angle);              // off perpendicular
      const int id = impl.ids.id(EntityKind::Curve, ex.Current());
      // Parallel wins a tie: along one edge is across the other, and "parallel" says it plainly.
      if (parallel < best || (parallel <= best + 1e-9 && snap.alignment == "perpendicular")) {
        best = parallel, snap.curve = id, snap.alignment = "parallel", snap.angle_deg = parallel;
        dir = angle < 90 ? e : e.Reversed();
      } else if (perpendicular < best - 1e-9) {
        gp_Dir across = normal.Crossed(e);
        if (across.Dot(gp_Vec(pa, pb)) < 0) across.Reverse();
        best = perpendicular, snap.curve = id, snap.alignment = "perpendicular", snap.angle_deg = perpendicular;
        dir = across;
      }
    }
  }
  // Extended past the volume's box on both sides of the midpoint.
  double reach = pa.Distance(pb);
  if (const auto* v = impl.find_volume(volume_id)) {
    Bnd_Box box;
    BRepBndLib::Add(v->solid, box);
    if (!box.IsVoid()) reach = std::sqrt(box.SquareExtent()) + mid.Distance(gp_Pnt((box.CornerMin().XYZ() + box.CornerMax().XYZ()) / 2));
  }
  const gp_Pnt ea = mid.Translated(gp_Vec(dir) * -reach), eb = mid.Translated(gp_Vec(dir) * reach);
  snap.a = {ea.X(), ea.Y(), ea.Z()}, snap.b = {eb.X(), eb.Y(), eb.Z()};
  char text[160];
  if (snap.curve)
    std::snprintf(text, sizeof text, "line made %s to curve %d (%.2f degrees off), extended through volume %d",
                  snap.alignment.c_str(), snap.curve, snap.angle_deg, volume_id);
  else
    std::snprintf(text, sizeof text, "line kept as drawn, extended through volume %d", volume_id);
  snap.decision = text;
  return snap;
}

}  // namespace hexpen::core
