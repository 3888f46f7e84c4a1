#pragma once
// A grid of unit quads in the xy plane, for the tests of the planar quad operations:
// nx x ny quads on [0, nx] x [0, ny], node i + (nx + 1) j at (i, j), each quad turning about +z.
#include <array>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hexpen::core {

struct UnitGrid {
  std::vector<MeshPoint> nodes;
  std::vector<std::array<int, 4>> quads;
  std::vector<bool> boundary;  // node n on the grid's rim
};

inline UnitGrid unit_grid(int nx, int ny) {
  UnitGrid g;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      g.nodes.push_back({double(i), double(j), 0});
      g.boundary.push_back(i == 0 || j == 0 || i == nx || j == ny);
    }
  const int row = nx + 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) g.quads.push_back({i + row * j, i + 1 + row * j, i + 1 + row * (j + 1), i + row * (j + 1)});
  return g;
}

}  // namespace hexpen::core
