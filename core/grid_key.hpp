#pragma once
// Private to core/: the key of a cube of a regular grid, for finding points near a point.
#include <array>
#include <cmath>
#include <cstdint>

namespace hexpen::core {

// The key of the cube of side `cell` that holds p, moved by (dx, dy, dz) cubes: 21 bits per axis,
// wrapping, so far cubes may share a key (a lookup still checks its points' distances).
inline std::uint64_t grid_key(const std::array<double, 3>& p, double cell, int dx = 0, int dy = 0, int dz = 0) {
  auto axis = [&](double x, int d) { return std::uint64_t(std::int64_t(std::floor(x / cell)) + d) & 0x1fffff; };
  return axis(p[0], dx) << 42 | axis(p[1], dy) << 21 | axis(p[2], dz);
}

}  // namespace hexpen::core
