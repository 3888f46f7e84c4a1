#pragma once
#include "core/model.hpp"

namespace hexpen::core {

// The bundled default model, after Fig. 16 of the pen-UI paper: a 100 x 60 x 40 mm block
// (x, y, z from the origin) with two orthogonal through holes of radius 10 mm, one along z at
// (x, y) = (25, 30) and one along y at (x, z) = (75, 20). Neither sweep direction meshes the whole
// block; a cut between the holes (near x = 50) gives two sweepable halves.
struct TwoHoleBlock {
  double length = 100, depth = 60, height = 40;
  double hole_radius = 10;
  double z_hole_x = 25, y_hole_x = 75;
};

Model make_two_hole_block(const TwoHoleBlock& params = {});

}  // namespace hexpen::core
