#include "core/hex_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hexpen::core {
namespace {

// VTK / Gmsh hex8 order: bottom 0-1-2-3 counter-clockwise seen from the top 4-5-6-7.
std::array<MeshPoint, 8> unit_cube() {
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
}

TEST(HexScaledJacobian, IsOneForACubeOfAnySizeAndPlace) {
  EXPECT_DOUBLE_EQ(hex_scaled_jacobian(unit_cube()), 1);
  auto box = unit_cube();
  for (auto& p : box) p = {10 + 3 * p[0], -4 + 0.5 * p[1], 7 * p[2]};
  EXPECT_DOUBLE_EQ(hex_scaled_jacobian(box), 1);
}

TEST(HexScaledJacobian, IsMinusOneForAnInvertedCube) {
  auto c = unit_cube();
  std::swap(c[1], c[3]), std::swap(c[5], c[7]);  // bottom and top turned the other way
  EXPECT_DOUBLE_EQ(hex_scaled_jacobian(c), -1);
}

TEST(HexScaledJacobian, IsTheSineOfTheShearAngleForAParallelepiped) {
  // Top shifted by tan(30 deg) in x: corner frames meet at 60 degrees, det = sin 60.
  auto c = unit_cube();
  for (int i = 4; i < 8; ++i) c[i][0] += std::tan(M_PI / 6);
  EXPECT_NEAR(hex_scaled_jacobian(c), std::sin(M_PI / 3), 1e-12);
}

TEST(HexScaledJacobian, IsZeroForACollapsedCorner) {
  auto c = unit_cube();
  c[6] = c[2];  // edge 2-6 of zero length
  EXPECT_LE(hex_scaled_jacobian(c), 0);
}

TEST(QualitySummary, GivesMinMeanSharesAndHistogram) {
  const auto q = summarise_quality({1.0, 0.9, 0.4, 0.1});
  EXPECT_DOUBLE_EQ(q.min, 0.1);
  EXPECT_DOUBLE_EQ(q.mean, 0.6);
  EXPECT_DOUBLE_EQ(q.below_0_2, 0.25);
  EXPECT_DOUBLE_EQ(q.below_0_5, 0.5);
  EXPECT_EQ(q.histogram[19], 2);  // 0.9 and 1.0
  EXPECT_EQ(q.histogram[14], 1);  // 0.4
  EXPECT_EQ(summarise_quality({}).hexes, 0u);
}

TEST(HexEdgeRatio, IsTheShortestEdgeOverTheLongest) {
  EXPECT_DOUBLE_EQ(hex_edge_ratio(unit_cube()), 1);
  auto slab = unit_cube();
  for (auto& p : slab) p[2] *= 0.005;  // 1 x 1 x 0.005: a scaled Jacobian of 1, and thin
  EXPECT_DOUBLE_EQ(hex_scaled_jacobian(slab), 1);
  EXPECT_DOUBLE_EQ(hex_edge_ratio(slab), 0.005);
}

TEST(EdgeRatioSummary, GivesTheLeastAndCountsTheThin) {
  HexMesh mesh;
  for (const auto& p : unit_cube()) mesh.nodes.push_back(p);
  for (const auto& p : unit_cube()) mesh.nodes.push_back({p[0] + 2, p[1], 0.005 * p[2]});
  mesh.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}, {8, 9, 10, 11, 12, 13, 14, 15}};
  const auto s = summarise_edge_ratios(mesh);
  EXPECT_DOUBLE_EQ(s.min, 0.005);
  EXPECT_EQ(s.thin, 1u);
  EXPECT_DOUBLE_EQ(summarise_edge_ratios(HexMesh{}).min, 1);
}

TEST(WorstHex, IsTheLeastScaledJacobiansHexWithItsVolumeAndCentre) {
  // Two unit cubes side by side in two blocks, the second sheared.
  HexMesh mesh;
  for (const auto& p : unit_cube()) mesh.nodes.push_back(p);
  for (const auto& p : unit_cube()) mesh.nodes.push_back({p[0] + 2 + 0.5 * p[2], p[1], p[2]});
  mesh.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}, {8, 9, 10, 11, 12, 13, 14, 15}};
  mesh.blocks = {{3, "map", {0}}, {7, "sweep", {1}}};
  std::vector<double> sj;
  for (int h = 0; h < 2; ++h) sj.push_back(hex_scaled_jacobian(mesh, h));
  const auto w = worst_hex(mesh, sj);
  EXPECT_EQ(w.hex, 1);
  EXPECT_EQ(w.volume_id, 7);
  EXPECT_DOUBLE_EQ(w.scaled_jacobian, sj[1]);
  EXPECT_NEAR(w.centre[0], 2.75, 1e-12);
  EXPECT_NEAR(w.centre[2], 0.5, 1e-12);
  EXPECT_EQ(worst_hex(mesh, sj, &mesh.blocks[0]).hex, 0);  // within one block
  EXPECT_EQ(worst_hex(HexMesh{}, {}).hex, -1);
}

}  // namespace
}  // namespace hexpen::core
