#include "input/stroke.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "input/stroke_smoothing.hpp"
#include "input/tablet_mapping.hpp"

namespace hexpen::input {
namespace {

PenSample sample(bool contact, double x, Tool tool = Tool::Pen, bool prox = true) {
  PenSample s;
  s.in_proximity = prox;
  s.contact = contact && prox;
  s.x_mm = x;
  s.tool = tool;
  return s;
}

TEST(StrokeBuilder, KeepsContactSamplesAndLeavesHoverOut) {
  StrokeBuilder b;
  EXPECT_FALSE(b.feed(sample(false, 0)));
  EXPECT_FALSE(b.feed(sample(true, 1)));
  EXPECT_FALSE(b.feed(sample(true, 2)));
  auto done = b.feed(sample(false, 3));
  ASSERT_TRUE(done);
  EXPECT_EQ(done->samples.size(), 2u);
  EXPECT_DOUBLE_EQ(done->samples.back().x_mm, 2);
}

TEST(StrokeBuilder, EndsAStrokeWhenTheDeviceGoesAwayOrTheToolChanges) {
  StrokeBuilder b;
  b.feed(sample(true, 1));
  auto unplugged = b.finish();  // the source ended mid-stroke
  ASSERT_TRUE(unplugged);
  EXPECT_EQ(unplugged->samples.size(), 1u);
  EXPECT_FALSE(b.finish());
  b.feed(sample(true, 1));
  auto flipped = b.feed(sample(true, 2, Tool::Eraser));
  ASSERT_TRUE(flipped);
  EXPECT_EQ(flipped->tool, Tool::Pen);
  EXPECT_TRUE(b.in_stroke());  // the eraser's stroke has begun
}

// libinput's smoothing: the mean of the last 4 positions.
struct FourSampleAverage {
  std::deque<double> xs;
  PenSample apply(PenSample s) {
    xs.push_back(s.x_mm);
    if (xs.size() > 4) xs.pop_front();
    double sum = 0;
    for (double x : xs) sum += x;
    s.x_mm = sum / xs.size();
    return s;
  }
};

TEST(StrokeSmoother, TrailsAConstantSpeedPenByOneIntervalWhereLibinputTrailsByOneAndAHalf) {
  StrokeSmoother ours;
  FourSampleAverage libinput;
  EXPECT_NEAR(measure_lag_intervals(ours), 1.0, 1e-9);
  EXPECT_NEAR(ours.lag_intervals(), 1.0, 1e-12);
  EXPECT_NEAR(measure_lag_intervals(libinput), 1.5, 1e-9);
}

TEST(StrokeSmoother, StartsEachStrokeAtThePen) {
  StrokeSmoother s;
  s.apply(sample(true, 0));
  s.apply(sample(true, 10));
  s.apply(sample(false, 50));  // lifted
  EXPECT_DOUBLE_EQ(s.apply(sample(true, 100)).x_mm, 100);
}

TEST(TabletMapping, KeepsProportionsAndCentresTheUsedArea) {
  // A 16:10 tablet on a 4:3 window: the sides of the tablet go unused.
  TabletMapping m(160, 100, {0, 0, 800, 600});
  auto centre = m.map(80, 50);
  EXPECT_NEAR(centre.x, 400, 1e-9);
  EXPECT_NEAR(centre.y, 300, 1e-9);
  auto top_left = m.map(80 - 100 * 4.0 / 3 / 2, 0);
  EXPECT_NEAR(top_left.x, 0, 1e-9);
  EXPECT_NEAR(top_left.y, 0, 1e-9);
}

TEST(TabletMapping, UnmapIsTheInverseOfMapInEveryRotation) {
  for (int rotation : {0, 90, 180, 270}) {
    TabletMapping m(224, 140, {10, 20, 1200, 900}, rotation);
    for (auto [x, y] : {std::pair{30.0, 40.0}, {112.0, 70.0}, {200.0, 130.0}}) {
      const auto back = m.unmap(m.map(x, y));
      EXPECT_NEAR(back.first, x, 1e-9) << rotation;
      EXPECT_NEAR(back.second, y, 1e-9) << rotation;
    }
  }
}

TEST(TabletMapping, RotatesForLeftHandedAndPortraitUse) {
  TabletMapping flipped(100, 100, {0, 0, 100, 100}, 180);
  auto p = flipped.map(10, 20);
  EXPECT_NEAR(p.x, 90, 1e-9);
  EXPECT_NEAR(p.y, 80, 1e-9);
  TabletMapping portrait(100, 100, {0, 0, 100, 100}, 90);
  auto q = portrait.map(10, 20);
  EXPECT_NEAR(q.x, 80, 1e-9);
  EXPECT_NEAR(q.y, 10, 1e-9);
  EXPECT_THROW(TabletMapping(100, 100, {0, 0, 100, 100}, 45), std::invalid_argument);
}

}  // namespace
}  // namespace hexpen::input
