#include "core/spread_subset.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hexpen::core {
namespace {

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// 20000 random points on a 10 x 10 square, thinned to points 0.5 apart.
std::vector<std::array<double, 3>> dense_square() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 10);
  std::vector<std::array<double, 3>> points(20000);
  for (auto& p : points) p = {u(rng), u(rng), 0};
  return points;
}

TEST(SpreadSubset, KeptPointsAreAtLeastRApartAndCoverEveryPointWithinR) {
  const auto points = dense_square();
  const auto kept = spread_subset(points, 0.5);
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = i + 1; j < kept.size(); ++j) ASSERT_GE(distance(points[kept[i]], points[kept[j]]), 0.5);
  for (const auto& p : points) {
    double nearest = 1e300;
    for (std::size_t k : kept) nearest = std::min(nearest, distance(p, points[k]));
    ASSERT_LT(nearest, 0.5);
  }
  // Disks of radius 0.25 round the kept points do not overlap: at most the hexagonal packing's
  // 4.6 per unit area; a maximal random packing holds about two thirds of that.
  EXPECT_GT(kept.size(), 250u);
  EXPECT_LT(kept.size(), 470u);
}

TEST(SpreadSubset, KeepsTheFirstPointOfEachClumpInOrder) {
  const std::vector<std::array<double, 3>> points{{0, 0, 0}, {0.1, 0, 0}, {2, 0, 0}, {2, 0.1, 0}, {-2, 0, 0}};
  EXPECT_EQ(spread_subset(points, 1), (std::vector<std::size_t>{0, 2, 4}));
}

TEST(SpreadSubset, ARadiusOfZeroKeepsEveryPoint) {
  EXPECT_EQ(spread_subset({{0, 0, 0}, {0, 0, 0}}, 0).size(), 2u);
}

}  // namespace
}  // namespace hexpen::core
