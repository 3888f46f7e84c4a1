#include "gestures/normalise.hpp"

#include <gtest/gtest.h>

namespace hexpen::gestures {
namespace {

TEST(Normalise, RemovesPositionAndSizeButKeepsAspect) {
  Stroke2D small = {{10, 10}, {12, 10}, {12, 11}};
  Stroke2D big = {{-500, 200}, {-300, 200}, {-300, 300}};
  auto a = normalise(small), b = normalise(big);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].x, b[i].x, 1e-12);
    EXPECT_NEAR(a[i].y, b[i].y, 1e-12);
  }
  EXPECT_NEAR(a[1].x - a[0].x, 1.0, 1e-12);  // longer side scaled to 1
  EXPECT_NEAR(a[2].y - a[1].y, 0.5, 1e-12);  // aspect 2:1 kept
  EXPECT_NEAR(a[0].x + a[1].x + a[2].x, 0.0, 1e-12);  // centroid at the origin
}

TEST(Normalise, OnlyTranslatesAPoint) {
  auto p = normalise({{5, 7}, {5, 7}});
  EXPECT_DOUBLE_EQ(p[0].x, 0);
  EXPECT_DOUBLE_EQ(p[1].y, 0);
}

}  // namespace
}  // namespace hexpen::gestures
