#include "core/quad_smoothing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/core/unit_grid.hpp"

namespace hexpen::core {
namespace {

using Grid = UnitGrid;

// A 4 x 4 grid of unit quads in the xy plane with its inner nodes pushed off their places.
Grid distorted_grid() {
  Grid g = unit_grid(4, 4);
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    const int i = int(n) % 5, j = int(n) / 5;
    if (!g.boundary[n]) g.nodes[n][0] += 0.35 * ((i * 7 + j * 3) % 3 - 1), g.nodes[n][1] += 0.3 * ((i + j) % 2);
  }
  return g;
}

double worst(const Grid& g) {
  double m = 1;
  for (const auto& q : g.quads) m = std::min(m, quad_scaled_jacobian({g.nodes[q[0]], g.nodes[q[1]], g.nodes[q[2]], g.nodes[q[3]]}, {0, 0, 1}));
  return m;
}

TEST(QuadScaledJacobian, IsOneForASquareAndNegativeWhenTurnedOver) {
  EXPECT_DOUBLE_EQ(quad_scaled_jacobian({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}, {0, 0, 1}), 1);
  EXPECT_DOUBLE_EQ(quad_scaled_jacobian({{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}}, {0, 0, 1}), -1);
}

TEST(SmoothPlanarQuads, RestoresADistortedGridWithoutMovingItsBoundary) {
  Grid g = distorted_grid();
  const double before = worst(g);
  const auto boundary = g.nodes[0];
  EXPECT_GT(smooth_planar_quads(g.nodes, g.quads, g.boundary, {0, 0, 1}, 50), 0);
  EXPECT_GT(worst(g), before);
  EXPECT_GT(worst(g), 0.99);  // the regular grid is the optimum
  EXPECT_EQ(g.nodes[0], boundary);
}

TEST(SmoothPlanarQuads, NeverLowersTheWorstCorner) {
  // A fan of quads around a node of valence 3, where plain Laplacian smoothing can fold a quad.
  std::vector<MeshPoint> nodes{{0, 0, 0}, {2, 0, 0}, {1.2, 1.7, 0}, {-1, 1.7, 0}, {-2, 0, 0}, {-1, -1.7, 0}, {1, -1.7, 0}};
  std::vector<std::array<int, 4>> quads{{0, 1, 2, 3}, {0, 3, 4, 5}, {0, 5, 6, 1}};
  std::vector<bool> fixed{false, true, true, true, true, true, true};
  auto q = [&] {
    double m = 1;
    for (const auto& f : quads) m = std::min(m, quad_scaled_jacobian({nodes[f[0]], nodes[f[1]], nodes[f[2]], nodes[f[3]]}, {0, 0, 1}));
    return m;
  };
  const double before = q();
  smooth_planar_quads(nodes, quads, fixed, {0, 0, 1});
  EXPECT_GE(q(), before);
}

TEST(SmoothPlanarQuads, NeverLowersTheWorstCornerOfTheQuadsDroppedOntoASlantedPlane) {
  // Three quads round a node of valence 3 in a hexagon, its node pushed off the middle, dropped
  // along z onto the plane y + z = 0 (45 degrees): there its corners' sines times cos 45 are its
  // hexes' corners. Smoothed for both ends, the images' worst rises from where it started and
  // is no worse than smoothed for the quads alone.
  const double r = std::sqrt(3.0);
  const std::vector<MeshPoint> start{{0.6, -0.8, 0}, {2, 0, 0}, {1, r, 0}, {-1, r, 0}, {-2, 0, 0}, {-1, -r, 0}, {1, -r, 0}};
  const std::vector<std::array<int, 4>> quads{{0, 1, 2, 3}, {0, 3, 4, 5}, {0, 5, 6, 1}};
  const std::vector<bool> fixed{false, true, true, true, true, true, true};
  const DropOntoPlane slant{{0, 0, 1}, {0, 1 / std::sqrt(2.0), 1 / std::sqrt(2.0)}, 0};
  auto dropped_worst = [&](std::vector<MeshPoint> nodes) {
    for (auto& p : nodes) p[2] = -p[1];
    return planar_quad_quality(nodes, quads, slant.normal).min / std::sqrt(2.0);
  };
  auto alone = start, both = start;
  smooth_planar_quads(alone, quads, fixed, {0, 0, 1});
  smooth_planar_quads(both, quads, fixed, {0, 0, 1}, 15, &slant);
  EXPECT_GT(dropped_worst(both), dropped_worst(start) + 0.05);
  EXPECT_GE(dropped_worst(both), dropped_worst(alone) - 1e-12);
  EXPECT_EQ(both[1], start[1]);  // the boundary stays
}

TEST(EdgeNeighbours, EachNodeOnceInIncreasingOrder) {
  // A 2 x 2 grid: the centre (4) meets 1, 3, 5 and 7 along edges, not the diagonal corners.
  const auto g = unit_grid(2, 2);
  const auto neighbours = edge_neighbours(g.nodes.size(), g.quads);
  EXPECT_EQ(neighbours[4], (std::vector<int>{1, 3, 5, 7}));
  EXPECT_EQ(neighbours[0], (std::vector<int>{1, 3}));
}

TEST(QuadsAt, EachNodeListsTheQuadsUsingIt) {
  const auto g = unit_grid(2, 2);
  const auto at = quads_at(g.nodes.size(), g.quads);
  EXPECT_EQ(at[4], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(at[1], (std::vector<int>{0, 1}));
  EXPECT_EQ(at[8], (std::vector<int>{3}));
}

TEST(OrientPlanarQuads, TurnsTheOddQuadRoundLikeTheOthers) {
  Grid g = distorted_grid();
  std::swap(g.quads[5][1], g.quads[5][3]);
  EXPECT_LT(quad_scaled_jacobian({g.nodes[g.quads[5][0]], g.nodes[g.quads[5][1]], g.nodes[g.quads[5][2]], g.nodes[g.quads[5][3]]}, {0, 0, 1}), 0);
  orient_planar_quads(g.nodes, g.quads, {0, 0, 1});
  EXPECT_GT(worst(g), 0);
  // Seen from below, all of them turn the other way, and the majority decides.
  orient_planar_quads(g.nodes, g.quads, {0, 0, -1});
  EXPECT_GT(worst(g), 0);
}

TEST(PlanarQuadQuality, MeasuresAboutTheNormalTheQuadsTurnAbout) {
  Grid g = distorted_grid();
  const auto up = planar_quad_quality(g.nodes, g.quads, {0, 0, 1});
  const auto down = planar_quad_quality(g.nodes, g.quads, {0, 0, -1});
  EXPECT_DOUBLE_EQ(up.min, worst(g));
  EXPECT_DOUBLE_EQ(down.min, up.min);
  EXPECT_DOUBLE_EQ(down.mean, up.mean);
  EXPECT_GT(up.mean, up.min);
}

TEST(PlanarQuadQuality, GivesTheThinnestQuadsShortestEdgeOverItsLongest) {
  // Two unit squares and a strip 0.01 x 1 beside them: rated 1 all three, the strip thin.
  const std::vector<MeshPoint> nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2.01, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {2.01, 1, 0}};
  const std::vector<std::array<int, 4>> quads = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}};
  const auto q = planar_quad_quality(nodes, quads, {0, 0, 1});
  EXPECT_NEAR(q.min, 1, 1e-12);
  EXPECT_NEAR(q.edge_ratio_min, 0.01, 1e-9);
  EXPECT_LT(q.edge_ratio_min, kThinQuadEdgeRatio);
  EXPECT_DOUBLE_EQ(planar_quad_quality(nodes, {quads[0], quads[1]}, {0, 0, 1}).edge_ratio_min, 1);
}

TEST(SmoothPlanarQuads, SearchesAroundWhereTheMeansOfItsNeighboursFallShort) {
  // Four quads round a centre node whose outer nodes are skewed: the neighbours' mean and the
  // corners' mean both sit at (1, 1), worst 0.489, mean 0.714; the compass search finds better.
  std::vector<MeshPoint> nodes{{0.26, -0.23, 0}, {0.74, 0.21, 0}, {2.11, -0.11, 0}, {0.30, 1.28, 0}, {1, 1, 0},
                               {1.99, 1.16, 0},  {-0.14, 1.92, 0}, {1.31, 2.31, 0},  {2.13, 2.11, 0}};
  const std::vector<std::array<int, 4>> quads{{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}};
  std::vector<bool> fixed(9, true);
  fixed[4] = false;
  const auto before = planar_quad_quality(nodes, quads, {0, 0, 1});
  smooth_planar_quads(nodes, quads, fixed, {0, 0, 1});
  const auto after = planar_quad_quality(nodes, quads, {0, 0, 1});
  // Its worst quad lifted first, 0.489 -> 0.701 (raising the four together got 0.583), then
  // the mean 0.714 -> 0.828.
  EXPECT_GT(after.min, 0.69) << "was " << before.min;
  EXPECT_GT(after.mean, 0.82) << "was " << before.mean;
}

}  // namespace
}  // namespace hexpen::core
