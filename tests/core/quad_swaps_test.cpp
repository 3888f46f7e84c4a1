#include "core/quad_swaps.hpp"

#include <gtest/gtest.h>

#include "core/quad_smoothing.hpp"
#include "tests/core/unit_grid.hpp"

namespace hexpen::core {
namespace {

constexpr MeshPoint kUp{0, 0, 1};

// A 4 x 2 grid of unit quads on [0, 4] x [0, 2] (node i + 5 j at (i, j)), its boundary nodes fixed.
UnitGrid grid() { return unit_grid(4, 2); }

TEST(QuadsHexagon, WalksRoundTwoQuadsFromTheirSharedEdgesEnd) {
  // Two unit squares side by side sharing the edge from node 1 to node 4 (1 before 4 in the first).
  const std::array<int, 4> left{0, 1, 4, 5}, right{1, 2, 3, 4};
  const auto h = quads_hexagon(left, right, 1, 4);
  ASSERT_TRUE(h.has_value());
  EXPECT_EQ(*h, (std::array<int, 6>{4, 5, 0, 1, 2, 3}));
  EXPECT_FALSE(quads_hexagon(left, right, 4, 1).has_value());  // the edge runs 1 to 4 in `left`
  EXPECT_FALSE(quads_hexagon(left, left, 1, 4).has_value());    // a quad shares all its edges with itself
}

TEST(SplitHexagon, CutsAlongTheDiagonalFromCornerKAndGivesBackTheTwoQuadsAtZero) {
  const std::array<int, 6> h{4, 5, 0, 1, 2, 3};
  const auto back = split_hexagon(h, 0);
  EXPECT_EQ(back[0], (std::array<int, 4>{4, 5, 0, 1}));
  EXPECT_EQ(back[1], (std::array<int, 4>{1, 2, 3, 4}));
  const auto across = split_hexagon(h, 1);
  EXPECT_EQ(across[0], (std::array<int, 4>{5, 0, 1, 2}));
  EXPECT_EQ(across[1], (std::array<int, 4>{2, 3, 4, 5}));
}

TEST(SwapEdgesRoundWorstQuads, SplitsTwoQuadsAlongTheirHexagonsBetterDiagonal) {
  // The 2 x 1 rectangle [0, 2] x [0, 1], its six nodes on its boundary: split from corner to
  // corner, each quad has a straight angle (0); across the middle, two unit squares (1).
  std::vector<MeshPoint> nodes{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}};
  std::vector<std::array<int, 4>> quads{{0, 1, 2, 3}, {3, 4, 5, 0}};
  const std::vector<bool> fixed(6, true);
  ASSERT_LT(planar_quad_quality(nodes, quads, kUp).min, 1e-9);
  EXPECT_EQ(swap_edges_round_worst_quads(nodes, quads, fixed, kUp, 0.5, 0.5), 1);
  EXPECT_DOUBLE_EQ(planar_quad_quality(nodes, quads, kUp).min, 1);
}

TEST(SwapEdgesRoundWorstQuads, SwapsOnlyRoundQuadsUnderItsBar) {
  // The rectangle's corner-to-corner split with its two middle nodes pushed out, 0.35 each way:
  // its worst quad between 0.5 and 0.7, across the middle over 0.9.
  const std::vector<MeshPoint> nodes{{0, 0, 0}, {1, -0.35, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1.35, 0}, {0, 1, 0}};
  const std::vector<std::array<int, 4>> split{{0, 1, 2, 3}, {3, 4, 5, 0}};
  const std::vector<bool> fixed(6, true);
  const double worst = planar_quad_quality(nodes, split, kUp).min;
  ASSERT_GT(worst, 0.5);
  ASSERT_LT(worst, 0.7);
  auto kept = split, swapped = split;
  auto kept_nodes = nodes, swapped_nodes = nodes;
  EXPECT_EQ(swap_edges_round_worst_quads(kept_nodes, kept, fixed, kUp, 0.5, 0.5), 0);
  EXPECT_EQ(kept, split);
  EXPECT_EQ(swap_edges_round_worst_quads(swapped_nodes, swapped, fixed, kUp, 0.7, 0.5), 1);
  EXPECT_GT(planar_quad_quality(swapped_nodes, swapped, kUp).min, 0.9);
}

TEST(SwapEdgesRoundWorstQuads, TurnsAnInnerEdgeBackAndLetsTheSmoothingSquareItsNodes) {
  // The grid's quads (1 2 7 6) and (2 3 8 7) made into (1 2 3 8) and (8 7 6 1): node 7, inside,
  // keeps three quads and lands off its place; the worst quad is under 0.5. Turned back and
  // smoothed, the grid is square again.
  UnitGrid g = grid();
  g.quads[1] = {1, 2, 3, 8};
  g.quads[2] = {8, 7, 6, 1};
  g.nodes[7] = {2.3, 1.2, 0};
  ASSERT_LT(planar_quad_quality(g.nodes, g.quads, kUp).min, 0.5);
  EXPECT_GE(swap_edges_round_worst_quads(g.nodes, g.quads, g.boundary, kUp, 0.5, 0.5), 1);
  EXPECT_GT(planar_quad_quality(g.nodes, g.quads, kUp).min, 0.99);
}

TEST(SwapEdgesRoundWorstQuads, MendsEachOfTwoEquallyBadPlaces) {
  // The rectangle's bad split twice, side by side, [0, 2] and [2, 4] x [0, 1]: mending one leaves
  // the worst quad as bad as before, and counts even so.
  std::vector<MeshPoint> nodes{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}, {3, 0, 0}, {4, 0, 0}, {4, 1, 0}, {3, 1, 0}};
  std::vector<std::array<int, 4>> quads{{0, 1, 2, 3}, {3, 4, 5, 0}, {2, 6, 7, 8}, {8, 9, 3, 2}};
  const std::vector<bool> fixed(nodes.size(), true);
  EXPECT_EQ(swap_edges_round_worst_quads(nodes, quads, fixed, kUp, 0.5, 0.5), 2);
  EXPECT_DOUBLE_EQ(planar_quad_quality(nodes, quads, kUp).min, 1);
}

TEST(SwapEdgesRoundWorstQuads, LeavesAMeshWithNoQuadUnderTheThresholdAsItIs) {
  UnitGrid g = grid();
  g.nodes[7] = {2.2, 1.1, 0};  // every quad still over 0.9
  const UnitGrid before = g;
  EXPECT_EQ(swap_edges_round_worst_quads(g.nodes, g.quads, g.boundary, kUp, 0.5, 0.5), 0);
  EXPECT_EQ(g.quads, before.quads);
  EXPECT_EQ(g.nodes, before.nodes);
}

}  // namespace
}  // namespace hexpen::core
