#pragma once
// Imprint and merge, so that neighbouring volumes share conformal surfaces and one mesh.
// OpenCASCADE's General Fuse does what Cubit splits into two steps: imprint splits surfaces where
// neighbours touch them and shares the coincident pieces; merge only shares surfaces that
// coincide wholly (gluing), and leaves partial overlaps to imprint.
#include "core/model.hpp"

namespace hexpen::core {

struct ImprintMergeResult {
  Model model;
  int shared_before = 0, shared_after = 0;  // surfaces bounding two volumes
};

ImprintMergeResult imprint_all(const Model& model);
ImprintMergeResult merge_all(const Model& model);

}  // namespace hexpen::core
