#pragma once
// Private to core/: the pieces a straight sweep cuts a linking face's edges into. The sweep
// carries every vertex of its outline, at whatever level, up and down the whole face (its
// columns of nodes stand on them), so each edge of the face square to the sweep is meshed in
// pieces, one between each two such vertices next to each other along it. Where the levels are
// split at different places (two blocks on top of the volume, cut at x = 0.23, two below it, cut
// at 0.88), the interval assignment needs the pieces themselves: with the levels' sums alone,
// 16 + 2 above and 14 + 4 below agree, but the sweep lays 16 on [0, 0.23] below too.
#include <TopoDS_Edge.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>

#include <optional>
#include <utility>
#include <vector>

namespace hexpen::core {

// Each edge of a level and the pieces along it, in order: its count is theirs summed.
using PieceSpans = std::vector<std::pair<TopoDS_Edge, std::vector<TopoDS_Edge>>>;

// For a linking face's edges by level (each level's edges square to the sweep along `along`),
// split at the projections along it of `vertices` (the volume's) that lie on the face's line.
// The pieces are edges at the first level, between each two breaks next to each other; one of
// `pieces` (the volume's so far: faces stacked along the sweep share its columns) where it lies
// along it, else a new one, added. Nothing when the edges are not all straight along one line
// covering the same stretch at every level, or when every level already has a vertex at every
// break (the levels' sums say it all).
std::optional<PieceSpans> level_pieces(const std::vector<std::pair<double, std::vector<TopoDS_Edge>>>& levels,
                                       const std::vector<gp_Pnt>& vertices, const gp_Dir& along, double tolerance,
                                       std::vector<TopoDS_Edge>& pieces);

// The nodes the sweep's columns put on `edge` (a level's edge, straight), from its first vertex
// (TopExp::FirstVertex) to its last: each of `pieces` (those along it, in PieceSpans) evenly
// cut into its count of `counts`. Empty when they do not cover it end to end.
std::vector<gp_Pnt> nodes_along_pieces(const TopoDS_Edge& edge, const std::vector<TopoDS_Edge>& pieces, const std::vector<int>& counts,
                                       double tolerance);

}  // namespace hexpen::core
