#pragma once
// Reads a hex mesh back: Gmsh .msh (any version Gmsh reads, so also meshes made elsewhere),
// through Gmsh's own reader. Hexes of each 3D entity become one block; other elements are
// left out. For drawing meshes (`hexpen snapshot --mesh`) and for checking what was written.
#include <string>

#include "core/hex_mesh.hpp"

namespace hexpen::core {

// Throws ModelError naming the file when it cannot be read or holds no eight-node hexes.
HexMesh read_hex_mesh(const std::string& path);

}  // namespace hexpen::core
