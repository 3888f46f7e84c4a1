#pragma once
#include <array>

namespace hexpen::core {

// An infinite plane through `point` with unit `normal` (normalised by whoever builds it).
struct Plane {
  std::array<double, 3> normal{0, 0, 1};
  std::array<double, 3> point{0, 0, 0};
};

}  // namespace hexpen::core
