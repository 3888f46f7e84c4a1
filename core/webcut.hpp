#pragma once
// Webcuts: split volumes by a cutting surface, keeping only the pieces inside each target
// volume. Each function returns the new model and leaves its argument untouched, so a command
// that fails changes nothing.
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/plane.hpp"

namespace hexpen::core {

struct CutResult {
  Model model;
  std::vector<int> cut_volumes;      // targets the surface split
  std::vector<int> new_volumes;      // IDs of the pieces that got new IDs
};

// Splits `volume_ids` (empty = all) by the plane. Throws ModelError when an ID is unknown or
// the plane cuts none of the targets (misses them or only touches them).
// The first piece of a split volume (in OpenCASCADE's result order) keeps the volume's ID.
CutResult webcut_with_plane(const Model& model, const std::vector<int>& volume_ids, const Plane& plane);

}  // namespace hexpen::core
