#include "core/snap_circle.hpp"

#include <gtest/gtest.h>

#include "core/perforated_plate.hpp"
#include "core/session.hpp"
#include "core/two_hole_block.hpp"

namespace hexpen::core {
namespace {

// The two-hole block's z hole: radius 10 about (25, 30), through the top face z = 40.
class SnapCircle : public ::testing::Test {
 protected:
  Model block = make_two_hole_block();
  SnapIndex index{block};
  const SnapTolerances tol{5, 1, 6, 0};
};

TEST_F(SnapCircle, ACircleDrawnRoundAHoleIsMadeConcentricWithIt) {
  const auto s = snap_circle(index, {{27, 28.5, 40}, {0, 0, 1}, 16}, tol);
  EXPECT_EQ(s.alignment, "concentric") << s.decision;
  EXPECT_NEAR(s.circle.centre[0], 25, 1e-9);
  EXPECT_NEAR(s.circle.centre[1], 30, 1e-9);
  EXPECT_NEAR(s.circle.centre[2], 40, 1e-9);  // in the drawn circle's plane
  EXPECT_NEAR(s.circle.radius, 16, 1e-12);    // its own radius
  EXPECT_NEAR(s.centre_distance, 2.5, 1e-9);
  EXPECT_NE(s.curve, 0);
  EXPECT_NE(s.decision.find("concentric with curve"), std::string::npos) << s.decision;
}

TEST_F(SnapCircle, ACircleDrawnOnAHolesEdgeIsLaidOnIt) {
  const auto s = snap_circle(index, {{25.5, 30, 40}, {0, 0, -1}, 10.4}, tol);
  EXPECT_EQ(s.alignment, "overlap") << s.decision;
  EXPECT_NEAR(s.circle.radius, 10, 1e-9);
  EXPECT_NEAR(s.circle.axis[2], -1, 1e-12);  // the drawn orientation is kept
}

TEST_F(SnapCircle, FarFromEveryCircularCurveOrWithSnappingOffItIsKept) {
  EXPECT_EQ(snap_circle(index, {{50, 30, 40}, {0, 0, 1}, 8}, tol).alignment, "none");
  EXPECT_EQ(snap_circle(index, {{27, 28.5, 40}, {0, 0, 1}, 16}, tol, false).alignment, "none");
  // The y hole's circles are across the drawn circle's axis: not candidates.
  EXPECT_EQ(snap_circle(index, {{75, 0.5, 20}, {0, 0, 1}, 12}, tol).alignment, "none");
}

TEST_F(SnapCircle, ADegenerateCircleIsNoSnapNoCrash) {
  EXPECT_NE(snap_circle(index, {{0, 0, 0}, {0, 0, 0}, 5}, tol).decision.find("no snap"), std::string::npos);
  EXPECT_NE(snap_circle(index, {{0, 0, 0}, {0, 0, 1}, 0}, tol).decision.find("no snap"), std::string::npos);
}

TEST(SnapIndex, FindsTheFewCurvesNearAStrokeAmongMany) {
  const Model plate = make_perforated_plate(6, 60, 5);  // holes of radius 3 every 10, centres at 5, 15, ...
  const SnapIndex index(plate);
  EXPECT_EQ(index.size(), 3u * 36 + 12);  // two circles and a seam a hole, and the box's edges
  const auto near = index.near({{14, 14, 5}, {16, 16, 5}}, 0.5);
  ASSERT_FALSE(near.empty());
  for (const SnapCurve* c : near) {  // only the hole at (15, 15)
    if (c->kind == SnapCurve::Kind::Circle) {
      EXPECT_NEAR(c->centre[0], 15, 1e-9);
    }
  }
  EXPECT_LE(near.size(), 3u);
  EXPECT_TRUE(index.near({{100, 100, 100}}, 1).empty());
}

TEST(SessionCommand, ASheetSweptFromACircleCutsTheRingRoundAHole) {
  Session session;
  session.execute("brick x 40 y 40 z 10");
  const double before = session.model().total_volume();
  const auto done = session.execute(
      "webcut volume 1 with sheet swept from circle centre 0 0 5 axis 0 0 1 radius 12 along 0 0 -1");
  EXPECT_EQ(session.model().volumes().size(), 2u) << done.message;
  EXPECT_NEAR(session.model().total_volume(), before, 1e-9 * before);
  EXPECT_THROW(session.execute("webcut volume all with sheet swept from circle centre 0 0 5 axis 0 0 1 radius -1 along 0 0 1"),
               CommandError);
  EXPECT_THROW(session.execute("webcut volume all with sheet swept from circle centre 0 0 5 axis 0 0 1 radius 5 along 1 0 0"),
               std::exception);  // along the circle's plane: no area
  EXPECT_EQ(session.model().volumes().size(), 2u);
}

}  // namespace
}  // namespace hexpen::core
