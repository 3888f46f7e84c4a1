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

}  // namespace
}  // namespace hexpen::core
