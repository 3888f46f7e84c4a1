#include "core/level_pieces.hpp"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <gtest/gtest.h>

#include <vector>

namespace hexpen::core {
namespace {

// An edge along x at height z, from x = a to x = b (y = 0).
TopoDS_Edge along_x(double a, double b, double z) { return BRepBuilderAPI_MakeEdge(gp_Pnt(a, 0, z), gp_Pnt(b, 0, z)).Edge(); }

using Levels = std::vector<std::pair<double, std::vector<TopoDS_Edge>>>;

std::vector<gp_Pnt> ends_of(const Levels& levels) {
  std::vector<gp_Pnt> vertices;
  for (const auto& [level, edges] : levels)
    for (const auto& e : edges) vertices.push_back(BRep_Tool::Pnt(TopExp::FirstVertex(e))), vertices.push_back(BRep_Tool::Pnt(TopExp::LastVertex(e)));
  return vertices;
}

TEST(LevelPieces, CutsEachLevelAtTheVerticesOfEveryLevel) {
  // A face swept along z, split at x = 0.23 at its top and at 0.88 at its bottom: three pieces,
  // [0, 0.23], [0.23, 0.88] and [0.88, 2]; the top's second edge is the last two, the bottom's
  // first the first two.
  const Levels levels{{1.0, {along_x(0, 0.23, 1), along_x(0.23, 2, 1)}}, {0.0, {along_x(0, 0.88, 0), along_x(0.88, 2, 0)}}};
  std::vector<TopoDS_Edge> pieces;
  const auto spans = level_pieces(levels, ends_of(levels), gp_Dir(0, 0, 1), 1e-7, pieces);
  ASSERT_TRUE(spans);
  ASSERT_EQ(pieces.size(), 3u);
  ASSERT_EQ(spans->size(), 4u);
  const std::vector<std::size_t> expected{1, 2, 2, 1};
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ((*spans)[k].second.size(), expected[k]) << "edge " << k;
  EXPECT_TRUE((*spans)[0].second[0].IsSame(pieces[0]));
  EXPECT_TRUE((*spans)[2].second[1].IsSame(pieces[1]));
}

TEST(LevelPieces, AFaceStackedOnAnotherTakesItsPieces) {
  // Two faces of one volume, one above the other: the same columns cut both, so the same pieces.
  const Levels upper{{1.0, {along_x(0, 0.23, 1), along_x(0.23, 2, 1)}}, {0.5, {along_x(0, 2, 0.5)}}};
  const Levels lower{{0.5, {along_x(0, 2, 0.5)}}, {0.0, {along_x(0, 0.88, 0), along_x(0.88, 2, 0)}}};
  std::vector<gp_Pnt> vertices = ends_of(upper);
  for (const auto& p : ends_of(lower)) vertices.push_back(p);
  std::vector<TopoDS_Edge> pieces;
  ASSERT_TRUE(level_pieces(upper, vertices, gp_Dir(0, 0, 1), 1e-7, pieces));
  ASSERT_TRUE(level_pieces(lower, vertices, gp_Dir(0, 0, 1), 1e-7, pieces));
  EXPECT_EQ(pieces.size(), 3u);
}

TEST(LevelPieces, NothingWhereEveryLevelIsSplitAlike) {
  const Levels levels{{1.0, {along_x(0, 1, 1), along_x(1, 2, 1)}}, {0.0, {along_x(0, 1, 0), along_x(1, 2, 0)}}};
  std::vector<TopoDS_Edge> pieces;
  EXPECT_FALSE(level_pieces(levels, ends_of(levels), gp_Dir(0, 0, 1), 1e-7, pieces));
  EXPECT_TRUE(pieces.empty());
}

TEST(LevelPieces, AnEdgesNodesAreEachPieceEvenlyCut) {
  // [0, 2] along pieces [0, 0.4] (2 intervals) and [0.4, 2] (4): nodes every 0.2, then 0.4.
  const std::vector<TopoDS_Edge> pieces{along_x(0.4, 2, 1), along_x(0, 0.4, 1)};
  const auto nodes = nodes_along_pieces(along_x(0, 2, 0), pieces, {4, 2}, 1e-7);
  const std::vector<double> x{0, 0.2, 0.4, 0.8, 1.2, 1.6, 2};
  ASSERT_EQ(nodes.size(), x.size());
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(nodes[k].X(), x[k], 1e-12);
  EXPECT_NEAR(nodes[3].Z(), 0, 1e-12);  // on the edge, not at the pieces' level
  // From the edge's first vertex: the other way round, the other way along.
  EXPECT_NEAR(nodes_along_pieces(along_x(2, 0, 0), pieces, {4, 2}, 1e-7)[1].X(), 1.6, 1e-12);
  EXPECT_TRUE(nodes_along_pieces(along_x(0, 2, 0), {pieces[0]}, {4}, 1e-7).empty());  // a gap
}

}  // namespace
}  // namespace hexpen::core
