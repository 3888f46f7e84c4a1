#include "core/imprint_merge.hpp"

#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <Standard_Failure.hxx>
#include <TopTools_ListOfShape.hxx>

#include "core/model_impl.hpp"
#include "core/volume_check.hpp"

namespace hexpen::core {
namespace {

ImprintMergeResult general_fuse(const Model& model, BOPAlgo_GlueEnum glue, const char* name) {
  if (model.empty()) throw ModelError(std::string("there are no volumes to ") + name);
  ImprintMergeResult r{model, model.topology().shared_surfaces, 0};
  if (model.impl().volumes.size() < 2) {
    r.shared_after = r.shared_before;
    return r;
  }
  TopTools_ListOfShape arguments;
  for (const auto& v : model.impl().volumes) arguments.Append(v.solid);
  BRepAlgoAPI_BuilderAlgo fuse;
  fuse.SetArguments(arguments);
  fuse.SetGlue(glue);
  fuse.SetRunParallel(false);
  fuse.SetNonDestructive(true);
  try {
    fuse.Build();
  } catch (const Standard_Failure& e) {
    throw ModelError(std::string(name) + " failed in OpenCASCADE: " + e.GetMessageString());
  }
  if (!fuse.IsDone() || fuse.HasErrors()) throw ModelError(std::string(name) + " failed in OpenCASCADE");
  r.model.impl().replace_all(fuse.Shape(), fuse.History());
  if (r.model.impl().volumes.size() != model.impl().volumes.size())
    throw ModelError(std::string(name) +
                     " would change the number of volumes (they overlap): refused");
  check_volume_conserved(model, r.model, name);
  r.shared_after = r.model.topology().shared_surfaces;
  return r;
}

}  // namespace

ImprintMergeResult imprint_all(const Model& model) {
  return general_fuse(model, BOPAlgo_GlueOff, "imprint");
}

ImprintMergeResult merge_all(const Model& model) {
  return general_fuse(model, BOPAlgo_GlueFull, "merge");
}

}  // namespace hexpen::core
