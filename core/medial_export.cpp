#include "core/medial_export.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iomanip>

#include "core/model.hpp"

namespace hexpen::core {
namespace {

enum Part { kTrimmedSheet = 0, kFlap = 1, kJunction = 2, kMJunction = 3, kNJunction = 4, kTouchingSite = 5 };

struct PolyData {
  std::vector<Point3d> points;
  std::vector<std::vector<int>> polys, lines;
  std::vector<int> poly_volume, poly_group, poly_part, line_volume, line_group, line_part;

  int add(const Point3d& p) {
    points.push_back(p);
    return int(points.size()) - 1;
  }
  void add_line(const std::vector<Point3d>& line, int volume, int group, int part) {
    if (line.size() < 2) return;
    lines.emplace_back();
    for (const auto& p : line) lines.back().push_back(add(p));
    line_volume.push_back(volume), line_group.push_back(group), line_part.push_back(part);
  }
};

void write_cells(std::ofstream& out, const char* tag, const std::vector<std::vector<int>>& cells) {
  out << "<" << tag << ">\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : cells)
    for (int i : c) out << i << ' ';
  out << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for (const auto& c : cells) out << (offset += c.size()) << ' ';
  out << "\n</DataArray>\n</" << tag << ">\n";
}

void write_ints(std::ofstream& out, const char* name, const std::vector<int>& first, const std::vector<int>& second) {
  out << "<DataArray type=\"Int32\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (int v : first) out << v << ' ';  // VTK orders cell data verts, lines, strips, polys
  for (int v : second) out << v << ' ';
  out << "\n</DataArray>\n";
}

}  // namespace

void write_medial_vtp(const std::vector<MedialSummary>& volumes, const std::vector<CutSuggestion>& cuts,
                      const std::string& path) {
  PolyData d;
  for (const auto& m : volumes) {
    std::vector<int> group_of(m.sheets.size(), 0);
    for (const auto& g : m.groups)
      for (int s : g.sheets) group_of[s] = g.id;
    for (std::size_t s = 0; s < m.sheets.size(); ++s) {
      const auto& t = m.sheets[s].triangles;
      for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
        d.polys.push_back({});
        for (int k = 0; k < 3; ++k) d.polys.back().push_back(d.add({t[i + k][0], t[i + k][1], t[i + k][2]}));
        d.poly_volume.push_back(m.volume_id), d.poly_group.push_back(group_of[s]);
        d.poly_part.push_back(m.sheets[s].flap ? kFlap : kTrimmedSheet);
      }
    }
    std::vector<int> part(m.curves.size(), kJunction);
    for (const auto& j : m.junctions) part[j.curve] = j.kind == 'N' ? kNJunction : kMJunction;
    for (std::size_t c = 0; c < m.curves.size(); ++c) d.add_line(m.curves[c].polyline, m.volume_id, 0, part[c]);
  }
  for (const auto& cut : cuts)
    for (const auto& site : cut.sites) d.add_line(site.points, cut.volume_id, 0, kTouchingSite);

  std::ofstream out(path);
  if (!out) throw ModelError(path + ": cannot write: " + std::strerror(errno));
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
      << "<Piece NumberOfPoints=\"" << d.points.size() << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << d.lines.size()
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << d.polys.size() << "\">\n"
      << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : d.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  out << "</DataArray>\n</Points>\n";
  write_cells(out, "Lines", d.lines);
  write_cells(out, "Polys", d.polys);
  out << "<CellData Scalars=\"part\">\n";
  write_ints(out, "part", d.line_part, d.poly_part);
  write_ints(out, "volume", d.line_volume, d.poly_volume);
  write_ints(out, "group", d.line_group, d.poly_group);
  out << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  out.flush();
  if (!out) throw ModelError(path + ": write failed");
}

}  // namespace hexpen::core
