#pragma once
#include <string>

#include "core/model.hpp"

namespace hexpen::core {

// Splitting and gluing move no material, so a command whose result's total volume moves by more
// than kVolumeRelativeTolerance (or than the surfaces' OpenCASCADE tolerances allow,
// Model::volume_tolerance, whichever is larger) lost or invented material and is refused.
// This is a net for gross failures, not the 1e-9 of exact arithmetic: OpenCASCADE 7.6 integrates
// the volume of B-spline solids only to about 1e-7..1e-4 relative, and where its integral fails
// (solid_volume.hpp) the triangulated figure is good to about 1e-4.
constexpr double kVolumeRelativeTolerance = 1e-3;

// Throws ModelError naming `operation` when `after` does not hold the volume of `before`.
void check_volume_conserved(const Model& before, const Model& after, const std::string& operation);

}  // namespace hexpen::core
