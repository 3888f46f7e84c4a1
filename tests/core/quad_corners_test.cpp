#include "core/quad_corners.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/quad_smoothing.hpp"
#include "tests/core/unit_grid.hpp"

namespace hexpen::core {
namespace {

using Grid = UnitGrid;

// A 3 x 3 grid of unit quads on [0, 3] x [0, 3] (node i + 4 j at (i, j)), its boundary nodes.
Grid grid() { return unit_grid(3, 3); }

// The grid with its corner at (0, 0) split between two quads: the corner quad (0 1 5 4) and the
// one beside it (1 2 6 5) made into (0 1 2 6) and (0 6 5 4), both with a corner at (0, 0).
Grid split_corner() {
  Grid g = grid();
  g.quads[0] = {0, 1, 2, 6};
  g.quads[1] = {0, 6, 5, 4};
  return g;
}

int quads_at(const Grid& g, int node) {
  return int(std::count_if(g.quads.begin(), g.quads.end(), [&](const auto& q) { return std::find(q.begin(), q.end(), node) != q.end(); }));
}

TEST(UndivideCorners, GivesASquareCornerSplitBetweenTwoQuadsToOne) {
  Grid g = split_corner();
  ASSERT_EQ(quads_at(g, 0), 2);
  EXPECT_EQ(undivide_corners(g.nodes, g.quads, g.boundary, std::vector<bool>(g.quads.size(), true)), 1);
  EXPECT_EQ(quads_at(g, 0), 1);
  EXPECT_EQ(quads_at(g, 6), 4);
  // The two are the grid's unit squares again.
  EXPECT_DOUBLE_EQ(planar_quad_quality(g.nodes, g.quads, {0, 0, 1}).min, 1);
}

TEST(UndivideCorners, FindsTheTwoQuadsInEitherOrder) {
  Grid g = split_corner();
  std::swap(g.quads[0], g.quads[1]);
  EXPECT_EQ(undivide_corners(g.nodes, g.quads, g.boundary, std::vector<bool>(g.quads.size(), true)), 1);
  EXPECT_EQ(quads_at(g, 0), 1);
  EXPECT_DOUBLE_EQ(planar_quad_quality(g.nodes, g.quads, {0, 0, 1}).min, 1);
}

TEST(UndivideCorners, LeavesCornersNotAmongThoseAskedFor) {
  Grid g = split_corner();
  const auto before = g.quads;
  std::vector<bool> among(g.quads.size(), true);
  among[0] = among[1] = false;
  EXPECT_EQ(undivide_corners(g.nodes, g.quads, g.boundary, among), 0);
  EXPECT_EQ(g.quads, before);
}

TEST(UndivideCorners, LeavesTheGridAlone) {
  // Every boundary node in one quad (a corner) or two (a straight side, 180 degrees).
  Grid g = grid();
  EXPECT_EQ(undivide_corners(g.nodes, g.quads, g.boundary, std::vector<bool>(g.quads.size(), true)), 0);
}

TEST(UndivideCorners, LeavesACornerWhoseInnerNodeWouldKeepTwoQuads) {
  // The split corner with two of the other quads round its inner node (2, 1) taken away: that
  // node is in three, and would be left in two sharing two of its edges.
  Grid g = split_corner();
  g.quads.erase(g.quads.begin() + 5);  // (6 7 11 10)
  g.quads.erase(g.quads.begin() + 4);  // (5 6 10 9)
  ASSERT_EQ(quads_at(g, 6), 3);
  g.boundary[6] = false;  // (as it was: only the count round it differs)
  EXPECT_EQ(undivide_corners(g.nodes, g.quads, g.boundary, std::vector<bool>(g.quads.size(), true)), 0);
}

}  // namespace
}  // namespace hexpen::core
