#include "core/pick.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Surface.hxx>
#include <Precision.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <limits>

#include "core/model_impl.hpp"

namespace hexpen::core {
namespace {

Pick nearest(const Model& model, EntityKind kind, const std::array<double, 3>& p) {
  Pick best{0, std::numeric_limits<double>::infinity()};
  if (model.empty()) return {};
  const auto whole = model.impl().compound();
  TopTools_IndexedMapOfShape shapes;
  TopExp::MapShapes(whole, shape_type(kind), shapes);
  const TopoDS_Vertex v = BRepBuilderAPI_MakeVertex(gp_Pnt(p[0], p[1], p[2])).Vertex();
  for (int i = 1; i <= shapes.Extent(); ++i) {
    BRepExtrema_DistShapeShape d(v, shapes(i));
    if (d.IsDone() && d.Value() < best.distance) best = {model.impl().ids.id(kind, shapes(i)), d.Value()};
  }
  return best.id ? best : Pick{};
}

}  // namespace

Pick surface_nearest(const Model& model, const std::array<double, 3>& point) {
  return nearest(model, EntityKind::Surface, point);
}

Pick curve_nearest(const Model& model, const std::array<double, 3>& point) {
  return nearest(model, EntityKind::Curve, point);
}

int volume_of_surface(const Model& model, int surface_id) {
  for (const auto& v : model.impl().volumes)
    if (!model.impl().ids.find(EntityKind::Surface, surface_id, v.solid).IsNull()) return v.id;
  return 0;
}

std::vector<int> surfaces_of_volume(const Model& model, int volume_id) {
  std::vector<int> ids;
  if (const auto* v = model.impl().find_volume(volume_id))
    for (TopExp_Explorer ex(v->solid, TopAbs_FACE); ex.More(); ex.Next()) {
      const int id = model.impl().ids.id(EntityKind::Surface, ex.Current());
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    }
  return ids;
}

std::array<double, 3> surface_normal_at(const Model& model, int surface_id, const std::array<double, 3>& p) {
  TopoDS_Shape s = model.impl().ids.find(EntityKind::Surface, surface_id, model.impl().compound());
  if (s.IsNull()) throw ModelError("surface " + std::to_string(surface_id) + " does not exist");
  const TopoDS_Face face = TopoDS::Face(s);
  Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
  GeomAPI_ProjectPointOnSurf projection(gp_Pnt(p[0], p[1], p[2]), surface);
  if (!projection.IsDone() || projection.NbPoints() == 0)
    throw ModelError("cannot project the point onto surface " + std::to_string(surface_id));
  double u, v;
  projection.LowerDistanceParameters(u, v);
  GeomLProp_SLProps props(surface, u, v, 1, Precision::Confusion());
  if (!props.IsNormalDefined()) throw ModelError("surface " + std::to_string(surface_id) + " has no normal there");
  gp_Dir n = props.Normal();
  // Faces of a solid are oriented: a reversed face's outside is against its surface's normal.
  if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
  return {n.X(), n.Y(), n.Z()};
}

bool curve_is_periodic(const Model& model, int curve_id) {
  TopoDS_Shape s = model.impl().ids.find(EntityKind::Curve, curve_id, model.impl().compound());
  if (s.IsNull()) throw ModelError("curve " + std::to_string(curve_id) + " does not exist");
  BRepAdaptor_Curve c(TopoDS::Edge(s));
  return c.IsPeriodic() || c.GetType() == GeomAbs_Circle;
}

}  // namespace hexpen::core
