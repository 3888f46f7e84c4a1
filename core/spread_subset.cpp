#include "core/spread_subset.hpp"

#include <unordered_map>

#include "core/grid_key.hpp"

namespace hexpen::core {

std::vector<std::size_t> spread_subset(const std::vector<std::array<double, 3>>& points, double r) {
  std::vector<std::size_t> kept;
  if (!(r > 0)) {
    for (std::size_t i = 0; i < points.size(); ++i) kept.push_back(i);
    return kept;
  }
  // Kept points bucketed in cubes of side r: a point's rivals lie in its cube's 27 neighbours.
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  const double r2 = r * r;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    bool free = true;
    for (int n = 0; n < 27 && free; ++n) {
      // Its own cube first: with dense candidates the point that rules one out is mostly there.
      const int dx = (n % 3 + 1) % 3 - 1, dy = (n / 3 % 3 + 1) % 3 - 1, dz = (n / 9 + 1) % 3 - 1;
      const auto it = grid.find(grid_key(p, r, dx, dy, dz));
      if (it == grid.end()) continue;
      for (std::size_t k : it->second) {
        const auto& q = points[k];
        if ((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]) < r2) {
          free = false;
          break;
        }
      }
    }
    if (!free) continue;
    kept.push_back(i);
    grid[grid_key(p, r)].push_back(i);
  }
  return kept;
}

}  // namespace hexpen::core
