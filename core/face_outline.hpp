#pragma once
// Private to core/: a face's outline as the mesh sees it, its nodes in order round its one wire,
// and the corners where that outline turns. The structured grid and the triangle scheme both
// map a face from its corners, a side between two being one edge or several running on straight.
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Pnt.hxx>

#include <numbers>
#include <optional>
#include <vector>

#include "core/interval_assignment.hpp"

namespace hexpen::core {

// An outline turning by less than this at a vertex runs on straight there: no corner (a vertex
// a neighbour imprinted on a side).
constexpr double kFlatTurn = 20 * std::numbers::pi / 180;

struct FaceOutline {
  std::vector<gp_Pnt> points;             // round the wire, each edge's nodes (edge_nodes) from its start
  std::vector<TopoDS_Edge> segment_edge;  // segment i runs from point i to point i + 1 (the last back to 0)
  std::vector<int> joints;                // the points where each edge starts
};

// Nothing when the face has other than one wire or an edge has no nodes.
std::optional<FaceOutline> face_outline(const TopoDS_Face& face, const Intervals& intervals);

// The joints where the outline turns by kFlatTurn or more.
std::vector<int> outline_corners(const FaceOutline& outline);

// The point indices along each side, from each corner to the next round the outline.
std::vector<std::vector<int>> outline_sides(const FaceOutline& outline, const std::vector<int>& corners);

}  // namespace hexpen::core
