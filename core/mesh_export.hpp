#pragma once
// Writes a hex mesh as Gmsh .msh 4.1 (ASCII), VTK .vtu (XML, ASCII), Abaqus .inp or Exodus II
// (.exo/.e, through libexodusii): one element block per volume, side sets per surface
// (Exodus; Abaqus gets element sets per volume and surfaces per side set), the scaled
// Jacobian as cell data in .vtu. The format follows the file's extension.
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hexpen::core {

// Throws ModelError naming the path when the extension is unknown or the file cannot be written.
void write_mesh(const HexMesh& mesh, const std::vector<double>& scaled_jacobian, const std::string& path);

}  // namespace hexpen::core
