#include "core/affine_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hexpen::core {
namespace {

// A square's corners and mid-sides in the plane z = 0.
std::vector<MeshPoint> square() {
  return {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}, {0, 2, 0}, {0, 1, 0}};
}

TEST(AffineFit, ReproducesAFrustumsScalingAndLiftExactly) {
  // The top of a frustum: the square halved about its centre (1, 1) and lifted to z = 3.
  std::vector<MeshPoint> top;
  for (const auto& p : square()) top.push_back({1 + (p[0] - 1) / 2, 1 + (p[1] - 1) / 2, 3});
  const auto map = AffineMap::fit(square(), top);
  ASSERT_TRUE(map);
  const MeshPoint inner = (*map)({1.5, 0.5, 0});
  EXPECT_NEAR(inner[0], 1.25, 1e-12);
  EXPECT_NEAR(inner[1], 0.75, 1e-12);
  EXPECT_NEAR(inner[2], 3, 1e-12);
}

TEST(AffineFit, IsTheBestFitWhereNoAffineMapIsExact) {
  // One boundary point pulled out: the inner point moves by a share of the pull, not all of it.
  auto to = square();
  to[2][0] += 0.8;
  const auto map = AffineMap::fit(square(), to);
  ASSERT_TRUE(map);
  const MeshPoint centre = (*map)({1, 1, 0});
  EXPECT_GT(centre[0], 1);
  EXPECT_LT(centre[0], 1 + 0.8 / 2);
  EXPECT_NEAR(centre[2], 0, 1e-12);
}

TEST(AffineFit, RefusesPointsOnOneLine) {
  const std::vector<MeshPoint> line{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_FALSE(AffineMap::fit(line, line));
  EXPECT_FALSE(AffineMap::fit({{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}}));
}

}  // namespace
}  // namespace hexpen::core
