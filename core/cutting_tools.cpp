// The sheets of the cutting tools other than the plane; each goes through webcut_with_tool().
#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepOffsetAPI_MakeFilling.hxx>
#include <BRepOffsetAPI_MakePipe.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GeomAbs_SurfaceType.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <GeomLib.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BoundedSurface.hxx>
#include <Geom_Plane.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_Surface.hxx>
#include <Precision.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_HSequenceOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax1.hxx>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>

#include <cmath>

#include "core/model_impl.hpp"
#include "core/webcut_impl.hpp"

namespace hexpen::core {
namespace {

double diagonal(const Bnd_Box& box) { return std::sqrt(box.SquareExtent()); }

TopoDS_Face surface_by_id(const Model& model, int id) {
  TopoDS_Shape s = model.impl().ids.find(EntityKind::Surface, id, model.impl().compound());
  if (s.IsNull()) throw ModelError("surface " + std::to_string(id) + " does not exist");
  return TopoDS::Face(s);
}

TopoDS_Edge curve_by_id(const Model& model, int id) {
  TopoDS_Shape s = model.impl().ids.find(EntityKind::Curve, id, model.impl().compound());
  if (s.IsNull()) throw ModelError("curve " + std::to_string(id) + " does not exist");
  return TopoDS::Edge(s);
}

// The axis of a circular curve: what "about curve N" revolves around.
gp_Ax1 axis_of(const Model& model, int curve_id) {
  BRepAdaptor_Curve c(curve_by_id(model, curve_id));
  if (c.GetType() != GeomAbs_Circle)
    throw ModelError("curve " + std::to_string(curve_id) + " is not circular: it has no axis to revolve about");
  return c.Circle().Axis();
}

gp_Pnt pnt(const Point3& p) { return gp_Pnt(p[0], p[1], p[2]); }

TopoDS_Wire polygon(const Polyline& points) {
  BRepBuilderAPI_MakePolygon poly;
  for (const auto& p : points) poly.Add(pnt(p));
  if (!poly.IsDone()) throw ModelError("the polyline has fewer than two distinct points");
  return poly.Wire();
}

}  // namespace

CutResult webcut_with_extended_surface(const Model& model, const std::vector<int>& volume_ids, int surface_id) {
  const TopoDS_Face face = surface_by_id(model, surface_id);
  return webcut_with_tool(model, volume_ids, [&](const Bnd_Box& box) -> TopoDS_Shape {
    const double grow = 2 * diagonal(box);
    Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
    if (auto trimmed = Handle(Geom_RectangularTrimmedSurface)::DownCast(surface)) surface = trimmed->BasisSurface();
    GeomAdaptor_Surface adaptor(surface);
    double u0, u1, v0, v1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    if (adaptor.GetType() == GeomAbs_BSplineSurface || adaptor.GetType() == GeomAbs_BezierSurface) {
      Handle(Geom_BoundedSurface) bounded = Handle(Geom_BoundedSurface)::DownCast(surface->Copy());
      for (bool in_u : {true, false})
        for (bool after : {true, false}) GeomLib::ExtendSurfByLength(bounded, grow, 1, in_u, after);
      return BRepBuilderAPI_MakeFace(bounded, Precision::Confusion()).Face();
    }
    // Elementary surfaces: periodic directions close, the others grow past the box, except the
    // V of cones and spheres, which cannot grow past their apex or poles.
    const bool v_bounded = adaptor.GetType() == GeomAbs_Cone || adaptor.GetType() == GeomAbs_Sphere;
    if (adaptor.IsUPeriodic()) u0 = 0, u1 = adaptor.UPeriod();
    else u0 -= grow, u1 += grow;
    if (adaptor.IsVPeriodic()) v0 = 0, v1 = adaptor.VPeriod();
    else if (!v_bounded) v0 -= grow, v1 += grow;
    return BRepBuilderAPI_MakeFace(surface, u0, u1, v0, v1, Precision::Confusion()).Face();
  }, "sheet extended from surface " + std::to_string(surface_id));
}

CutResult webcut_with_swept_polyline(const Model& model, const std::vector<int>& volume_ids,
                                     const Polyline& polyline, const Point3& direction) {
  if (polyline.size() < 2) throw ModelError("the polyline needs at least two points");
  gp_Vec dir(direction[0], direction[1], direction[2]);
  if (dir.Magnitude() < 1e-12) throw ModelError("the sweep direction is zero");
  dir.Normalize();
  return webcut_with_tool(model, volume_ids, [&](const Bnd_Box& box) -> TopoDS_Shape {
    const double grow = 2 * diagonal(box);
    // Extend the end segments so the sheet crosses the whole volume.
    Polyline points = polyline;
    auto extend = [&](const Point3& from, Point3& end) {
      gp_Vec t(pnt(from), pnt(end));
      if (t.Magnitude() < 1e-12) return;
      t.Normalize();
      for (int k = 0; k < 3; ++k) end[k] += grow * t.Coord(k + 1);
    };
    extend(points[1], points[0]);
    extend(points[points.size() - 2], points.back());
    for (std::size_t i = 1; i < points.size(); ++i) {
      gp_Vec seg(pnt(points[i - 1]), pnt(points[i]));
      if (seg.Magnitude() > 1e-12 && seg.Normalized().IsParallel(dir, 1e-6))
        throw ModelError("the sweep direction lies along the stroke: the sheet would have no area");
    }
    gp_Trsf back;
    back.SetTranslation(-grow * dir);
    TopoDS_Shape start = BRepBuilderAPI_Transform(polygon(points), back).Shape();
    return BRepPrimAPI_MakePrism(start, 2 * grow * dir).Shape();
  }, "swept sheet");
}

CutResult webcut_with_swept_circle(const Model& model, const std::vector<int>& volume_ids, const Point3& centre,
                                   const Point3& axis, double radius, const Point3& direction) {
  if (!(radius > 0)) throw ModelError("the circle's radius must be positive");
  gp_Vec normal(axis[0], axis[1], axis[2]), dir(direction[0], direction[1], direction[2]);
  if (normal.Magnitude() < 1e-12) throw ModelError("the circle's axis is zero");
  if (dir.Magnitude() < 1e-12) throw ModelError("the sweep direction is zero");
  normal.Normalize(), dir.Normalize();
  if (std::abs(normal.Dot(dir)) < 1e-6)
    throw ModelError("the sweep direction lies in the circle's plane: the sheet would have no area");
  return webcut_with_tool(model, volume_ids, [&](const Bnd_Box& box) -> TopoDS_Shape {
    const double grow = 2 * diagonal(box) + radius;
    const gp_Circ circle(gp_Ax2(pnt(centre).Translated(-grow * dir), gp_Dir(normal)), radius);
    return BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeEdge(circle).Edge(), 2 * grow * dir).Shape();
  }, "swept circle");
}

CutResult webcut_with_revolved_curve(const Model& model, const std::vector<int>& volume_ids, int curve_id,
                                     int axis_curve_id) {
  const gp_Ax1 axis = axis_of(model, axis_curve_id);
  const TopoDS_Edge edge = curve_by_id(model, curve_id);
  return webcut_with_tool(model, volume_ids, [&](const Bnd_Box& box) -> TopoDS_Shape {
    TopoDS_Shape profile = edge;
    BRepAdaptor_Curve c(edge);
    if (c.GetType() == GeomAbs_Line) {  // a straight profile grows past the volume
      const double grow = 2 * diagonal(box);
      gp_Lin line = c.Line();
      profile = BRepBuilderAPI_MakeEdge(line, c.FirstParameter() - grow, c.LastParameter() + grow).Edge();
    }
    return BRepPrimAPI_MakeRevol(profile, axis, 2 * M_PI).Shape();
  }, "sheet revolved from curve " + std::to_string(curve_id));
}

CutResult webcut_with_revolved_surface(const Model& model, const std::vector<int>& volume_ids,
                                       int surface_id, int axis_curve_id) {
  const gp_Ax1 axis = axis_of(model, axis_curve_id);
  const TopoDS_Face face = surface_by_id(model, surface_id);
  return webcut_with_tool(model, volume_ids, [&](const Bnd_Box&) -> TopoDS_Shape {
    return BRepPrimAPI_MakeRevol(face, axis, 2 * M_PI).Shape();
  }, "solid revolved from surface " + std::to_string(surface_id));
}

CutResult webcut_with_surface_along_curve(const Model& model, const std::vector<int>& volume_ids,
                                          int surface_id, int curve_id) {
  const TopoDS_Face face = surface_by_id(model, surface_id);
  const TopoDS_Edge spine = curve_by_id(model, curve_id);
  return webcut_with_tool(model, volume_ids, [&](const Bnd_Box&) -> TopoDS_Shape {
    BRepOffsetAPI_MakePipe pipe(BRepBuilderAPI_MakeWire(spine).Wire(), face);
    pipe.Build();
    if (!pipe.IsDone()) throw ModelError("surface " + std::to_string(surface_id) +
                                         " cannot be swept along curve " + std::to_string(curve_id));
    return pipe.Shape();
  }, "surface " + std::to_string(surface_id) + " swept along curve " + std::to_string(curve_id));
}

CutResult webcut_with_loop(const Model& model, const std::vector<int>& volume_ids,
                           const std::vector<int>& curve_ids) {
  if (curve_ids.empty()) throw ModelError("the loop needs curves");
  Handle(TopTools_HSequenceOfShape) edges = new TopTools_HSequenceOfShape;
  for (int id : curve_ids) edges->Append(curve_by_id(model, id));
  Handle(TopTools_HSequenceOfShape) wires;
  ShapeAnalysis_FreeBounds::ConnectEdgesToWires(edges, Precision::Confusion(), false, wires);
  if (wires->Length() != 1 || !BRep_Tool::IsClosed(wires->Value(1)))
    throw ModelError("the curves do not form one closed loop");
  const TopoDS_Wire wire = TopoDS::Wire(wires->Value(1));
  return webcut_with_tool(model, volume_ids, [&](const Bnd_Box&) -> TopoDS_Shape {
    BRepBuilderAPI_MakeFace planar(wire, /*OnlyPlane=*/true);
    if (planar.IsDone()) return planar.Face();
    BRepOffsetAPI_MakeFilling filling;  // a non-planar loop: a surface through its edges
    for (TopExp_Explorer ex(wire, TopAbs_EDGE); ex.More(); ex.Next())
      filling.Add(TopoDS::Edge(ex.Current()), GeomAbs_C0);
    filling.Build();
    if (!filling.IsDone()) throw ModelError("no surface fills the loop");
    return filling.Shape();
  }, "loop surface");
}

CutResult webcut_with_loft(const Model& model, const std::vector<int>& volume_ids,
                           const std::vector<Polyline>& sections) {
  if (sections.size() < 2) throw ModelError("a loft needs two or more polylines");
  return webcut_with_tool(model, volume_ids, [&](const Bnd_Box&) -> TopoDS_Shape {
    BRepOffsetAPI_ThruSections loft(/*isSolid=*/false, /*ruled=*/false);
    for (const auto& s : sections) loft.AddWire(polygon(s));
    loft.CheckCompatibility(false);
    loft.Build();
    if (!loft.IsDone()) throw ModelError("the polylines cannot be lofted");
    return loft.Shape();
  }, "lofted sheet");
}

}  // namespace hexpen::core
