#pragma once
#include <string>

#include "core/model.hpp"

namespace hexpen::core {

// Splitting and gluing move no material, so a command whose result's total volume moves by more
// than kVolumeRelativeTolerance (or than the surfaces' OpenCASCADE tolerances allow,
// Model::volume_tolerance, whichever is larger) lost or invented material and is refused.
// The first test is a net for gross failures on the fast figures; beyond it the verified ones
// (solid_volume.hpp: adaptive integration, a triangulation's cross-check, and the allowance of
// the faces' and edges' tolerances) decide.
constexpr double kVolumeRelativeTolerance = 1e-3;

// Throws ModelError naming `operation` when `after` does not hold the volume of `before`.
void check_volume_conserved(const Model& before, const Model& after, const std::string& operation);

}  // namespace hexpen::core
