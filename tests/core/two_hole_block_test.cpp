#include "core/two_hole_block.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace hexpen::core {
namespace {

TEST(TwoHoleBlock, HasTheVolumeOfABlockMinusTwoCylinders) {
  auto s = make_two_hole_block().summary();
  const double pi = std::numbers::pi;
  EXPECT_EQ(s.volumes, 1);
  EXPECT_NEAR(s.volume, 100 * 60 * 40 - pi * 100 * 40 - pi * 100 * 60, 1e-6 * s.volume);
  // Six planar sides and one cylindrical face per hole.
  EXPECT_EQ(s.surfaces, 8);
  EXPECT_NEAR(s.bbox[0], 0, 1e-6);
  EXPECT_NEAR(s.bbox[3], 100, 1e-6);
  EXPECT_NEAR(s.bbox[4], 60, 1e-6);
  EXPECT_NEAR(s.bbox[5], 40, 1e-6);
}

TEST(TwoHoleBlock, RejectsAHoleThatDoesNotFit) {
  TwoHoleBlock p;
  p.hole_radius = 25;
  EXPECT_THROW(make_two_hole_block(p), ModelError);
}

}  // namespace
}  // namespace hexpen::core
