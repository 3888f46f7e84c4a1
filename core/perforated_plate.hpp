#pragma once
#include "core/model.hpp"

namespace hexpen::core {

// A square plate, `size` across and `thickness` thick (x, y from the origin, z up), with a grid
// of `holes` x `holes` round through holes along z: a model with many curves (3 per hole: two
// circles and the seam), for snapping's benchmark and tests. 18 x 18 holes give 984 curves.
Model make_perforated_plate(int holes, double size = 200, double thickness = 10);

}  // namespace hexpen::core
