#include "core/pick.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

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

bool curve_is_periodic(const Model& model, int curve_id) {
  TopoDS_Shape s = model.impl().ids.find(EntityKind::Curve, curve_id, model.impl().compound());
  if (s.IsNull()) throw ModelError("curve " + std::to_string(curve_id) + " does not exist");
  BRepAdaptor_Curve c(TopoDS::Edge(s));
  return c.IsPeriodic() || c.GetType() == GeomAbs_Circle;
}

}  // namespace hexpen::core
