#pragma once
// An all-hex mesh of a decomposed model: shared nodes, eight-node hexes in VTK and Gmsh order
// (bottom face 0-1-2-3 turning about the axis towards the top face 4-5-6-7), one block per
// volume, and the boundary quads of each B-rep surface (side sets). No OpenCASCADE here.
#include <array>
#include <string>
#include <vector>

namespace hexpen::core {

using MeshPoint = std::array<double, 3>;
using Hex = std::array<int, 8>;  // node indices

struct MeshBlock {
  int volume_id = 0;
  std::string scheme;            // "map" or "sweep"
  std::vector<int> hexes;        // indices into HexMesh::hexes
};

// A hex face on a B-rep surface: hex index and local face (0..5, Exodus II numbering).
struct HexSide {
  int hex = 0, side = 0;
};

struct SideSet {
  int surface_id = 0;
  std::vector<HexSide> sides;
};

struct HexMesh {
  std::vector<MeshPoint> nodes;
  std::vector<Hex> hexes;
  std::vector<MeshBlock> blocks;
  std::vector<SideSet> side_sets;
};

// The four nodes of a hex's local face (Exodus II side numbering 1..6 as 0..5), ordered so that
// the face's normal points out of the hex.
std::array<int, 4> hex_side_nodes(const Hex& hex, int side);

}  // namespace hexpen::core
