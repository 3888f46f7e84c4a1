#include "core/webcut.hpp"

#include <BRepAlgoAPI_Check.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRep_Builder.hxx>
#include <Bnd_Box.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Pln.hxx>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/model_impl.hpp"
#include "core/volume_check.hpp"
#include "core/webcut_impl.hpp"

namespace hexpen::core {
namespace {

std::vector<const Model::Impl::Volume*> targets_of(const Model::Impl& impl, const std::vector<int>& ids) {
  std::vector<const Model::Impl::Volume*> out;
  if (ids.empty()) {
    for (const auto& v : impl.volumes) out.push_back(&v);
    return out;
  }
  for (int id : ids) {
    const auto* v = impl.find_volume(id);
    if (!v) throw ModelError("volume " + std::to_string(id) + " does not exist");
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  return out;
}

// A planar face covering the plane's section of the box, with margin: the cutting sheet.
TopoDS_Shape plane_sheet(const Plane& plane, const Bnd_Box& box) {
  gp_Dir n(plane.normal[0], plane.normal[1], plane.normal[2]);
  gp_Pnt p(plane.point[0], plane.point[1], plane.point[2]);
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  gp_Pnt centre((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2);
  double half = gp_Pnt(x0, y0, z0).Distance(gp_Pnt(x1, y1, z1)) + 1.0;
  gp_Pln pln(p, n);
  // Centre the sheet where the box's centre projects onto the plane.
  double u, v;
  gp_Vec d(p, centre);
  u = d.Dot(gp_Vec(pln.XAxis().Direction()));
  v = d.Dot(gp_Vec(pln.YAxis().Direction()));
  return BRepBuilderAPI_MakeFace(pln, u - half, u + half, v - half, v + half).Face();
}

}  // namespace

CutResult webcut_with_tool(const Model& model, const std::vector<int>& volume_ids,
                           const std::function<TopoDS_Shape(const Bnd_Box&)>& make_tool,
                           const std::string& tool_name) {
  const auto& impl = model.impl();
  if (impl.volumes.empty()) throw ModelError("there are no volumes to cut");
  auto targets = targets_of(impl, volume_ids);
  Bnd_Box box;
  TopTools_ListOfShape arguments;
  for (const auto* v : targets) {
    BRepBndLib::Add(v->solid, box);
    arguments.Append(v->solid);
  }
  TopTools_ListOfShape tools;
  try {
    TopoDS_Shape tool = make_tool(box);
    if (tool.IsNull()) throw ModelError("could not build the " + tool_name);
    // A sheet that crosses itself (a stroke drawn over itself, a sweep that folds) would split
    // the volume into pieces no user meant.
    if (!BRepAlgoAPI_Check(tool, /*bTestSE=*/false, /*bTestSI=*/true).IsValid())
      throw ModelError("the " + tool_name + " intersects itself");
    // A solid tool cuts with its boundary: the splitter is given the faces.
    if (TopExp_Explorer(tool, TopAbs_SOLID).More()) {
      for (TopExp_Explorer ex(tool, TopAbs_FACE); ex.More(); ex.Next()) tools.Append(ex.Current());
    } else {
      tools.Append(tool);
    }
  } catch (const Standard_Failure& e) {
    throw ModelError("could not build the " + tool_name + ": " + e.GetMessageString());
  }

  BRepAlgoAPI_Splitter splitter;
  splitter.SetArguments(arguments);
  splitter.SetTools(tools);
  splitter.SetRunParallel(false);  // deterministic order of the pieces
  try {
    splitter.Build();
  } catch (const Standard_Failure& e) {
    throw ModelError(std::string("the cut failed in OpenCASCADE: ") + e.GetMessageString());
  }
  if (!splitter.IsDone() || splitter.HasErrors()) throw ModelError("the cut failed in OpenCASCADE");

  CutResult result{model, {}, {}};
  for (const auto* v : targets)
    if (splitter.Modified(v->solid).Extent() > 1) result.cut_volumes.push_back(v->id);
  if (result.cut_volumes.empty())
    throw ModelError("the " + tool_name + " cuts none of the volumes (it misses them or only touches them)");

  // The new model: untouched volumes as they were, targets replaced by their pieces.
  std::set<int> target_ids;
  for (const auto* v : targets) target_ids.insert(v->id);
  TopoDS_Compound all;
  BRep_Builder builder;
  builder.MakeCompound(all);
  for (const auto& v : impl.volumes)
    if (!target_ids.count(v.id)) builder.Add(all, v.solid);
  builder.Add(all, splitter.Shape());

  auto before = model.volume_ids();
  result.model.impl().replace_all(all, splitter.History());
  for (int id : result.model.volume_ids())
    if (std::find(before.begin(), before.end(), id) == before.end()) result.new_volumes.push_back(id);
  check_volume_conserved(model, result.model, "webcut");
  return result;
}

CutResult webcut_with_plane(const Model& model, const std::vector<int>& volume_ids, const Plane& plane) {
  double len = std::hypot(plane.normal[0], plane.normal[1], plane.normal[2]);
  if (!(len > 1e-12)) throw ModelError("the plane's normal is zero");
  Plane unit = plane;
  for (auto& c : unit.normal) c /= len;
  return webcut_with_tool(model, volume_ids, [&](const Bnd_Box& box) { return plane_sheet(unit, box); },
                          "plane");
}

}  // namespace hexpen::core
