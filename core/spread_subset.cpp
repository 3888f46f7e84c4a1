#include "core/spread_subset.hpp"

#include <cstdint>
#include <unordered_map>

#include "core/grid_key.hpp"

namespace hexpen::core {

std::vector<std::size_t> spread_subset(const std::vector<std::array<double, 3>>& points, double r) {
  std::vector<std::size_t> kept;
  if (!(r > 0)) {
    for (std::size_t i = 0; i < points.size(); ++i) kept.push_back(i);
    return kept;
  }
  // Kept points bucketed in cubes of side r: a point's rivals lie in its cube's 27 neighbours. A
  // cube holds at most 8 points r apart (one per half-side sub-cube, whose diagonal is under r).
  struct Cube {
    std::uint32_t size = 0;
    std::size_t points[8];
  };
  std::unordered_map<std::uint64_t, Cube> grid;
  grid.reserve(points.size() / 4);
  const double r2 = r * r;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    bool free = true;
    for (int n = 0; n < 27 && free; ++n) {
      // Its own cube first: with dense candidates the point that rules one out is mostly there.
      const int dx = (n % 3 + 1) % 3 - 1, dy = (n / 3 % 3 + 1) % 3 - 1, dz = (n / 9 + 1) % 3 - 1;
      const auto it = grid.find(grid_key(p, r, dx, dy, dz));
      if (it == grid.end()) continue;
      for (std::uint32_t k = 0; k < it->second.size && free; ++k) {
        const auto& q = points[it->second.points[k]];
        free = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]) >= r2;
      }
    }
    if (!free) continue;
    Cube& cube = grid[grid_key(p, r)];
    if (cube.size == 8) continue;  // only rounding at the cube's corners gets here
    cube.points[cube.size++] = i;
    kept.push_back(i);
  }
  return kept;
}

}  // namespace hexpen::core
