#include "core/face_outline.hpp"

#include <BRepTools_WireExplorer.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Vec.hxx>

#include <cmath>

#include "core/quad_mesher.hpp"

namespace hexpen::core {

std::optional<FaceOutline> face_outline(const TopoDS_Face& face, const Intervals& intervals) {
  TopTools_IndexedMapOfShape wires;
  TopExp::MapShapes(face, TopAbs_WIRE, wires);
  if (wires.Extent() != 1) return std::nullopt;
  FaceOutline outline;
  for (BRepTools_WireExplorer w(TopoDS::Wire(wires(1)), face); w.More(); w.Next()) {
    const auto points = edge_nodes(w.Current(), intervals, w.CurrentVertex());
    if (points.size() < 2) return std::nullopt;
    outline.joints.push_back(int(outline.points.size()));
    for (std::size_t i = 0; i + 1 < points.size(); ++i) outline.points.push_back(points[i]), outline.segment_edge.push_back(w.Current());
  }
  return outline;
}

std::vector<int> outline_corners(const FaceOutline& outline) {
  const int n = int(outline.points.size());
  auto direction = [&](int from, int to) {
    const gp_Vec v(outline.points[from], outline.points[to]);
    return v.Magnitude() > 0 ? v.Normalized() : v;
  };
  std::vector<int> corners;
  for (int j : outline.joints)
    if (direction((j + n - 1) % n, j).Dot(direction(j, (j + 1) % n)) <= std::cos(kFlatTurn)) corners.push_back(j);
  return corners;
}

std::vector<std::vector<int>> outline_sides(const FaceOutline& outline, const std::vector<int>& corners) {
  const int n = int(outline.points.size());
  std::vector<std::vector<int>> sides(corners.size());
  for (std::size_t k = 0; k < corners.size(); ++k)
    for (int i = corners[k];; i = (i + 1) % n) {
      sides[k].push_back(i);
      if (i == corners[(k + 1) % corners.size()]) break;
    }
  return sides;
}

}  // namespace hexpen::core
