#include "pen/pointer_strokes.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace hexpen::pen {
namespace {

void drag(PointerStrokes& p, double x0, double x1, double t0, bool barrel) {
  p.press(x0, 10, 0.5, t0, barrel);
  for (int i = 1; i <= 10; ++i) p.move(x0 + (x1 - x0) * i / 10, 10, 0.5, t0 + i);
}

TEST(PointerStrokes, AGeometryStrokeIsReadyWhenItEnds) {
  PointerStrokes p;
  drag(p, 0, 100, 0, false);
  EXPECT_FALSE(p.take(5));  // still drawing
  ASSERT_EQ(p.ink().size(), 1u);
  EXPECT_EQ(p.ink().front()->size(), 11u);
  p.release(20);
  auto ready = p.take(20);
  ASSERT_TRUE(ready);
  EXPECT_FALSE(ready->barrel);
  ASSERT_EQ(ready->strokes.size(), 1u);
  EXPECT_DOUBLE_EQ(ready->strokes[0].back().x, 100);
  EXPECT_TRUE(p.ink().empty());
  EXPECT_FALSE(p.take(1000));
}

TEST(PointerStrokes, GestureStrokesWaitForTheNextStrokeOfTheGesture) {
  PointerStrokes p;
  drag(p, 0, 50, 0, true);  // the first line of an x
  p.release(1000);
  EXPECT_FALSE(p.take(1000 + gestures::kMultistrokeGapMs / 2));
  EXPECT_EQ(p.ink().size(), 1u);  // still inked while it waits
  drag(p, 50, 0, 1300, true);     // the second, within the gap
  p.release(1400);
  EXPECT_FALSE(p.take(1400 + gestures::kMultistrokeGapMs / 2));
  auto ready = p.take(1400 + gestures::kMultistrokeGapMs + 1);
  ASSERT_TRUE(ready);
  EXPECT_TRUE(ready->barrel);
  EXPECT_EQ(ready->strokes.size(), 2u);
}

TEST(PointerStrokes, AWaitingGestureGoesBeforeTheGeometryStrokeDrawnAfterIt) {
  PointerStrokes p;
  drag(p, 0, 50, 0, true);
  p.release(100);
  drag(p, 0, 80, 150, false);
  p.release(200);
  auto first = p.take(200), second = p.take(200);
  ASSERT_TRUE(first && second);
  EXPECT_TRUE(first->barrel);
  EXPECT_FALSE(second->barrel);
  EXPECT_DOUBLE_EQ(second->strokes[0].back().x, 80);
}

TEST(PointerStrokes, TheBarrelPressedMidStrokeMakesItAGesture) {
  PointerStrokes p;
  drag(p, 0, 50, 0, false);
  p.hold_barrel();
  p.release(100);
  EXPECT_FALSE(p.take(100));  // a gesture: it waits for the gap
  auto ready = p.take(100 + gestures::kMultistrokeGapMs + 1);
  ASSERT_TRUE(ready);
  EXPECT_TRUE(ready->barrel);
}

TEST(PointerStrokes, PointsThatAreNotNumbersAreDroppedAndMovesWithoutPressIgnored) {
  PointerStrokes p;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  p.move(1, 1, 1, 0);
  EXPECT_TRUE(p.ink().empty());
  p.press(nan, 1, 1, 0, false);
  p.move(2, nan, 1, 1);
  p.move(3, 3, nan, 2);
  p.release(3);
  auto ready = p.take(3);
  ASSERT_TRUE(ready);
  ASSERT_EQ(ready->strokes[0].size(), 1u);
  EXPECT_DOUBLE_EQ(ready->strokes[0][0].pressure, 1.0);
  p.press(1, 1, 1, 10, false);
  p.release(11);  // a press and release with no move is a one-point stroke, handled (and ignored) downstream
  EXPECT_TRUE(p.take(11));
}

}  // namespace
}  // namespace hexpen::pen
