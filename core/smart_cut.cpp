#include "core/smart_cut.hpp"

#include <BRep_Tool.hxx>
#include <Precision.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <TopTools_HSequenceOfShape.hxx>

#include "core/model_impl.hpp"
#include "core/pick.hpp"

namespace hexpen::core {
namespace {

bool closed_loop(const Model& model, const std::vector<int>& curves) {
  Handle(TopTools_HSequenceOfShape) edges = new TopTools_HSequenceOfShape;
  for (int id : curves) {
    TopoDS_Shape e = model.impl().ids.find(EntityKind::Curve, id, model.impl().compound());
    if (e.IsNull()) throw ModelError("curve " + std::to_string(id) + " does not exist");
    edges->Append(e);
  }
  Handle(TopTools_HSequenceOfShape) wires;
  ShapeAnalysis_FreeBounds::ConnectEdgesToWires(edges, Precision::Confusion(), false, wires);
  return wires->Length() == 1 && BRep_Tool::IsClosed(wires->Value(1));
}

}  // namespace

std::string choose_cut(const Model& model, const VolumeSelection& volumes, const std::vector<PickedEntity>& picks) {
  const std::string head = "webcut volume " + selection_text(volumes) + " with ";
  std::vector<int> surfaces, curves;
  for (const auto& p : picks) (p.kind == PickedEntity::Kind::Surface ? surfaces : curves).push_back(p.id);
  auto periodic = [&](int id) { return curve_is_periodic(model, id); };

  if (surfaces.size() == 1 && curves.empty())
    return head + "sheet extended from surface " + std::to_string(surfaces[0]);
  if (surfaces.size() == 1 && curves.size() == 1) {
    if (periodic(curves[0]))
      return head + "sheet revolved from surface " + std::to_string(surfaces[0]) + " about curve " +
             std::to_string(curves[0]);
    return head + "sweep surface " + std::to_string(surfaces[0]) + " along curve " + std::to_string(curves[0]);
  }
  if (surfaces.empty() && curves.size() == 2) {
    // The profile is the curve picked first unless only the first one is periodic.
    const bool second_axis = periodic(curves[1]), first_axis = periodic(curves[0]);
    if (second_axis || first_axis) {
      int profile = second_axis ? curves[0] : curves[1], axis = second_axis ? curves[1] : curves[0];
      return head + "sheet revolved from curve " + std::to_string(profile) + " about curve " + std::to_string(axis);
    }
  }
  if (surfaces.empty() && !curves.empty()) {
    if (closed_loop(model, curves)) {
      return head + "loop curve " + join_ids(curves);
    }
    throw ModelError(curves.size() == 2 ? "two curves: revolving needs one of them circular, and they do not close a loop"
                                        : "the picked curves do not form one closed loop");
  }
  if (surfaces.size() > 1) throw ModelError("more than one surface picked: pick one surface, with at most one curve");
  if (picks.empty()) throw ModelError("nothing picked");
  throw ModelError("no cutting operation takes one surface and " + std::to_string(curves.size()) + " curves");
}

}  // namespace hexpen::core
