#include "gestures/resample.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gestures/path_length.hpp"

namespace hexpen::gestures {
namespace {

TEST(PathLength, SumsSegmentLengths) {
  EXPECT_DOUBLE_EQ(path_length({{0, 0}, {3, 4}, {3, 10}}), 11.0);
  EXPECT_DOUBLE_EQ(path_length({{1, 1}}), 0.0);
  EXPECT_DOUBLE_EQ(path_length({}), 0.0);
}

TEST(Resample, SpacesPointsEquallyAlongAnLShape) {
  Stroke2D l = {{0, 0, 0}, {10, 0, 10}, {10, 10, 30}};
  auto r = resample(l, 5);  // spacing 5: (0,0) (5,0) (10,0) (10,5) (10,10)
  ASSERT_EQ(r.size(), 5u);
  EXPECT_NEAR(r[1].x, 5, 1e-12);
  EXPECT_NEAR(r[2].x, 10, 1e-12);
  EXPECT_NEAR(r[2].y, 0, 1e-12);
  EXPECT_NEAR(r[3].y, 5, 1e-12);
  EXPECT_NEAR(r[3].t_ms, 20, 1e-12);  // time interpolated along the segment
  EXPECT_DOUBLE_EQ(r[4].x, 10);
  EXPECT_DOUBLE_EQ(r[4].y, 10);
  for (std::size_t i = 1; i < r.size(); ++i)
    EXPECT_NEAR(std::hypot(r[i].x - r[i - 1].x, r[i].y - r[i - 1].y), 5, 1e-9);
}

TEST(Resample, KeepsTheEndsAndCountOnACurvedStroke) {
  Stroke2D arc;
  for (int i = 0; i <= 37; ++i)
    arc.push_back({std::cos(i * 0.1), std::sin(i * 0.1 * 1.3) * 2, double(i)});
  for (int n : {2, 3, 16, 64, 200}) {
    auto r = resample(arc, n);
    ASSERT_EQ(static_cast<int>(r.size()), n);
    EXPECT_DOUBLE_EQ(r.front().x, arc.front().x);
    EXPECT_DOUBLE_EQ(r.back().y, arc.back().y);
  }
}

TEST(Resample, HandlesDegenerateStrokes) {
  EXPECT_TRUE(resample({}, 8).empty());
  auto dot = resample({{2, 3}, {2, 3}}, 4);
  ASSERT_EQ(dot.size(), 4u);
  EXPECT_DOUBLE_EQ(dot[3].x, 2);
  EXPECT_THROW(resample({{0, 0}, {1, 1}}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hexpen::gestures
