#pragma once
// Picking entities by position: the surface or curve of the model nearest a point (the 3D point a
// ray from the viewer hits, or a stroke's end), by its stable ID.
#include <array>
#include <vector>

#include "core/model.hpp"

namespace hexpen::core {

struct Pick {
  int id = 0;             // 0 when the model has no such entity
  double distance = 0;    // from the point, mm
};

Pick surface_nearest(const Model& model, const std::array<double, 3>& point);
Pick curve_nearest(const Model& model, const std::array<double, 3>& point);

// The (first) volume a surface bounds; 0 when no volume has it.
int volume_of_surface(const Model& model, int surface_id);
// The IDs of the surfaces bounding a volume (empty for an unknown volume).
std::vector<int> surfaces_of_volume(const Model& model, int volume_id);

// The outward unit normal of a surface at the point of it nearest `point`: the direction a
// stroke drawn on that surface is swept along into a cutting sheet.
std::array<double, 3> surface_normal_at(const Model& model, int surface_id, const std::array<double, 3>& point);

// Whether the curve is periodic (a circle or closed curve): what revolve tools turn about.
bool curve_is_periodic(const Model& model, int curve_id);

}  // namespace hexpen::core
