#include "core/mesh_import.hpp"

#include <filesystem>
#include <unordered_map>

#include "core/gmsh_runtime.hpp"
#include "core/model.hpp"

namespace hexpen::core {

HexMesh read_hex_mesh(const std::string& path) {
  if (std::filesystem::path(path).extension() != ".msh")
    throw ModelError(path + ": only Gmsh .msh meshes can be read back");
  if (!std::filesystem::is_regular_file(path)) throw ModelError(path + ": no such file");
  const auto lock = lock_gmsh();
  HexMesh mesh;
  try {
    gmsh_api::clear();
    gmsh_api::open(path);
    std::vector<std::size_t> tags;
    std::vector<double> coords, params;
    gmsh_api::model::mesh::getNodes(tags, coords, params, -1, -1, true, false);
    std::unordered_map<std::size_t, int> index;
    for (std::size_t i = 0; i < tags.size(); ++i) {
      index[tags[i]] = int(i);
      mesh.nodes.push_back({coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]});
    }
    gmsh_api::vectorpair volumes;
    gmsh_api::model::getEntities(volumes, 3);
    for (const auto& [dim, tag] : volumes) {
      std::vector<std::size_t> hexes, nodes;
      gmsh_api::model::mesh::getElementsByType(5, hexes, nodes, tag);  // 5: eight-node hexahedron
      if (hexes.empty()) continue;
      MeshBlock block{tag, "read", {}};
      for (std::size_t h = 0; h < hexes.size(); ++h) {
        Hex hex;
        for (int k = 0; k < 8; ++k) {
          const auto found = index.find(nodes[8 * h + k]);
          if (found == index.end()) throw ModelError(path + ": hex " + std::to_string(hexes[h]) + " names a missing node");
          hex[k] = found->second;
        }
        block.hexes.push_back(int(mesh.hexes.size()));
        mesh.hexes.push_back(hex);
      }
      mesh.blocks.push_back(std::move(block));
    }
    gmsh_api::clear();
  } catch (const ModelError&) {
    gmsh_api::clear();
    throw;
  } catch (...) {  // Gmsh reports a bad file by throwing
    std::string why;
    gmsh_api::logger::getLastError(why);
    restart_gmsh(lock);
    throw ModelError(path + ": Gmsh cannot read it" + (why.empty() ? "" : ": " + why));
  }
  if (mesh.hexes.empty()) throw ModelError(path + ": holds no eight-node hexes");
  return mesh;
}

}  // namespace hexpen::core
