#include "core/mesh_export.hpp"

#include <exodusII.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "core/model.hpp"

namespace hexpen::core {
namespace {

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw ModelError(path + ": cannot write: " + std::strerror(errno));
  out << std::setprecision(17);
  return out;
}

void finish(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw ModelError(path + ": write failed");
}

void write_msh(const HexMesh& m, const std::string& path) {
  auto out = open_for_writing(path);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n" << m.blocks.size() << "\n";
  for (const auto& b : m.blocks) out << "3 " << b.volume_id << " \"volume " << b.volume_id << "\"\n";
  out << "$EndPhysicalNames\n";
  // One discrete volume entity per block, tagged and grouped by the volume's ID.
  out << "$Entities\n0 0 0 " << m.blocks.size() << "\n";
  for (const auto& b : m.blocks) {
    std::array<double, 6> box{1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    for (int h : b.hexes)
      for (int n : m.hexes[h])
        for (int c = 0; c < 3; ++c) box[c] = std::min(box[c], m.nodes[n][c]), box[c + 3] = std::max(box[c + 3], m.nodes[n][c]);
    out << b.volume_id;
    for (double v : box) out << ' ' << v;
    out << " 1 " << b.volume_id << " 0\n";
  }
  out << "$EndEntities\n";
  // Every node in the first volume's entity: Gmsh allows nodes of one entity used by others.
  const int first = m.blocks.empty() ? 1 : m.blocks.front().volume_id;
  out << "$Nodes\n1 " << m.nodes.size() << " 1 " << m.nodes.size() << "\n3 " << first << " 0 " << m.nodes.size() << "\n";
  for (std::size_t i = 0; i < m.nodes.size(); ++i) out << i + 1 << "\n";
  for (const auto& p : m.nodes) out << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
  out << "$EndNodes\n";
  out << "$Elements\n" << m.blocks.size() << ' ' << m.hexes.size() << " 1 " << m.hexes.size() << "\n";
  std::size_t tag = 1;
  for (const auto& b : m.blocks) {
    out << "3 " << b.volume_id << " 5 " << b.hexes.size() << "\n";
    for (int h : b.hexes) {
      out << tag++;
      for (int n : m.hexes[h]) out << ' ' << n + 1;
      out << "\n";
    }
  }
  out << "$EndElements\n";
  finish(out, path);
}

void write_vtu(const HexMesh& m, const std::vector<double>& sj, const std::string& path) {
  auto out = open_for_writing(path);
  std::vector<int> volume_of(m.hexes.size(), 0);
  for (const auto& b : m.blocks)
    for (int h : b.hexes) volume_of[h] = b.volume_id;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << m.nodes.size() << "\" NumberOfCells=\"" << m.hexes.size() << "\">\n"
      << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : m.nodes) out << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
  out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& h : m.hexes) {
    for (int n : h) out << n << ' ';
    out << "\n";
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 1; i <= m.hexes.size(); ++i) out << 8 * i << "\n";
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < m.hexes.size(); ++i) out << "12\n";
  out << "</DataArray>\n</Cells>\n<CellData Scalars=\"scaled_jacobian\">\n"
      << "<DataArray type=\"Int32\" Name=\"volume\" format=\"ascii\">\n";
  for (int v : volume_of) out << v << "\n";
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"scaled_jacobian\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < m.hexes.size(); ++i) out << (i < sj.size() ? sj[i] : 0.0) << "\n";
  out << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  finish(out, path);
}

void write_inp(const HexMesh& m, const std::string& path) {
  auto out = open_for_writing(path);
  out << "*HEADING\nhexpen all-hex mesh\n*NODE\n";
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    out << i + 1 << ", " << m.nodes[i][0] << ", " << m.nodes[i][1] << ", " << m.nodes[i][2] << "\n";
  for (const auto& b : m.blocks) {
    out << "*ELEMENT, TYPE=C3D8, ELSET=VOLUME_" << b.volume_id << "\n";
    for (int h : b.hexes) {
      out << h + 1;
      for (int n : m.hexes[h]) out << ", " << n + 1;
      out << "\n";
    }
  }
  // Abaqus C3D8 faces S1..S6 in Exodus II side order 5, 6, 1, 2, 3, 4.
  static constexpr int kAbaqusFace[6] = {3, 4, 5, 6, 1, 2};
  for (const auto& s : m.side_sets) {
    for (int f = 0; f < 6; ++f) {
      bool any = false;
      for (const auto& side : s.sides) any |= side.side == f;
      if (!any) continue;
      out << "*ELSET, ELSET=SURFACE_" << s.surface_id << "_S" << kAbaqusFace[f] << "\n";
      int count = 0;
      for (const auto& side : s.sides)
        if (side.side == f) out << side.hex + 1 << (++count % 16 ? ", " : "\n");
      if (count % 16) out << "\n";
    }
    out << "*SURFACE, NAME=SURFACE_" << s.surface_id << ", TYPE=ELEMENT\n";
    for (int f = 0; f < 6; ++f) {
      bool any = false;
      for (const auto& side : s.sides) any |= side.side == f;
      if (any) out << "SURFACE_" << s.surface_id << "_S" << kAbaqusFace[f] << ", S" << kAbaqusFace[f] << "\n";
    }
  }
  finish(out, path);
}

void write_exodus(const HexMesh& m, const std::string& path) {
  int cpu_ws = sizeof(double), io_ws = sizeof(double);
  const int exo = ex_create(path.c_str(), EX_CLOBBER, &cpu_ws, &io_ws);
  if (exo < 0) throw ModelError(path + ": cannot create the Exodus II file");
  auto check = [&](int status, const char* what) {
    if (status < 0) {
      ex_close(exo);
      throw ModelError(path + ": Exodus II " + what + " failed");
    }
  };
  check(ex_put_init(exo, "hexpen all-hex mesh", 3, int64_t(m.nodes.size()), int64_t(m.hexes.size()),
                    int64_t(m.blocks.size()), 0, int64_t(m.side_sets.size())),
        "init");
  std::vector<double> x, y, z;
  for (const auto& p : m.nodes) x.push_back(p[0]), y.push_back(p[1]), z.push_back(p[2]);
  check(ex_put_coord(exo, x.data(), y.data(), z.data()), "coordinates");
  for (const auto& b : m.blocks) {
    check(ex_put_elem_block(exo, b.volume_id, "HEX8", int64_t(b.hexes.size()), 8, 0), "element block");
    std::vector<int> conn;
    for (int h : b.hexes)
      for (int n : m.hexes[h]) conn.push_back(n + 1);
    check(ex_put_elem_conn(exo, b.volume_id, conn.data()), "connectivity");
  }
  // Side sets name elements by their global number, block after block.
  std::vector<int> number(m.hexes.size(), 0);
  int next = 1;
  for (const auto& b : m.blocks)
    for (int h : b.hexes) number[h] = next++;
  for (const auto& s : m.side_sets) {
    std::vector<int> elements, sides;
    for (const auto& side : s.sides) elements.push_back(number[side.hex]), sides.push_back(side.side + 1);
    check(ex_put_side_set_param(exo, s.surface_id, int64_t(elements.size()), 0), "side set");
    check(ex_put_side_set(exo, s.surface_id, elements.data(), sides.data()), "side set");
  }
  check(ex_close(exo), "close");
}

}  // namespace

void write_mesh(const HexMesh& mesh, const std::vector<double>& sj, const std::string& path) {
  auto ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".msh") return write_msh(mesh, path);
  if (ext == ".vtu") return write_vtu(mesh, sj, path);
  if (ext == ".inp") return write_inp(mesh, path);
  if (ext == ".exo" || ext == ".e" || ext == ".ex2") return write_exodus(mesh, path);
  throw ModelError(path + ": unknown mesh format '" + ext + "' (use .msh, .vtu, .inp or .exo)");
}

}  // namespace hexpen::core
