#include "core/without_instances.hpp"

#include <BRepBuilderAPI_Copy.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include <algorithm>
#include <unordered_map>

namespace hexpen::core {
namespace {

// Each face's, edge's and vertex's TShape with the location it first appeared under.
using Placements = std::unordered_map<const TopoDS_TShape*, TopLoc_Location>;

// Adds `shape`'s sub-shapes to `seen`; true when one of them appears under another location
// than it did before (in `shape` or in what `seen` held).
bool places_again(const TopoDS_Shape& shape, Placements& seen) {
  bool again = false;
  for (const auto kind : {TopAbs_FACE, TopAbs_EDGE, TopAbs_VERTEX})
    for (TopExp_Explorer ex(shape, kind); ex.More(); ex.Next()) {
      const auto [at, fresh] = seen.emplace(ex.Current().TShape().get(), ex.Current().Location());
      if (!fresh && !at->second.IsEqual(ex.Current().Location())) again = true;
    }
  return again;
}

// The solid rebuilt from a copy of each of its faces, sewn along the curves they share.
TopoDS_Shape resewn(const TopoDS_Shape& solid) {
  double tolerance = 1e-7;
  for (const auto kind : {TopAbs_VERTEX, TopAbs_EDGE}) tolerance = std::max(tolerance, BRep_Tool::MaxTolerance(solid, kind));
  BRepBuilderAPI_Sewing sewing(tolerance);
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) sewing.Add(BRepBuilderAPI_Copy(ex.Current()).Shape());
  sewing.Perform();
  BRepBuilderAPI_MakeSolid make;
  for (TopExp_Explorer ex(sewing.SewedShape(), TopAbs_SHELL); ex.More(); ex.Next()) make.Add(TopoDS::Shell(ex.Current()));
  if (!make.IsDone()) return solid;
  TopoDS_Solid out = make.Solid();
  BRepLib::OrientClosedSolid(out);
  return out;
}

}  // namespace

TopoDS_Shape without_instances(const TopoDS_Shape& shape) {
  Placements all;
  if (!places_again(shape, all)) return shape;
  TopoDS_Compound out;
  BRep_Builder builder;
  builder.MakeCompound(out);
  Placements seen;
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next()) {
    TopoDS_Shape solid = ex.Current();
    Placements own;
    const bool within = places_again(solid, own);
    const bool beside = std::any_of(own.begin(), own.end(), [&](const auto& placed) {
      const auto at = seen.find(placed.first);
      return at != seen.end() && !at->second.IsEqual(placed.second);
    });
    if (within) solid = resewn(solid);
    else if (beside) solid = BRepBuilderAPI_Copy(solid).Shape();
    places_again(solid, seen);
    builder.Add(out, solid);
  }
  return out;
}

}  // namespace hexpen::core
