#pragma once
// The smart choice of cutting operation from what the user picked (seeds 000 and 001): the
// count, kind, order and periodicity of the picked entities decide the tool, and the result is
// the journal command that performs it, so the journal records the concrete operation.
//   one surface                      -> extend the surface
//   a surface and a periodic curve   -> revolve the surface about the curve's axis
//   a curve and a periodic curve     -> revolve the curve about the other's axis
//   a surface and a curve            -> sweep the surface along the curve
//   curves forming one closed loop   -> fill the loop
#include <string>
#include <vector>

#include "core/command.hpp"
#include "core/model.hpp"

namespace hexpen::core {

struct PickedEntity {
  enum class Kind { Surface, Curve } kind;
  int id = 0;
};

// The command text for cutting `volumes` with the operation the picks call for. Throws
// ModelError saying why when nothing fits (two surfaces, an open chain of curves, ...).
std::string choose_cut(const Model& model, const VolumeSelection& volumes, const std::vector<PickedEntity>& picks);

}  // namespace hexpen::core
