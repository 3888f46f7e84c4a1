#include "core/snap_line.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/pick.hpp"
#include "core/session.hpp"

namespace hexpen::core {
namespace {

class SnapLine : public ::testing::Test {
 protected:
  SnapLine() { session.execute("brick x 100 y 60 z 40"); }  // centred: the top face is z = 20
  int top() const { return surface_nearest(session.model(), {10, 10, 20}).id; }
  static double angle_to_x(const LineSnap& s) {
    return std::atan2(std::abs(s.b[1] - s.a[1]), std::abs(s.b[0] - s.a[0])) * 180 / M_PI;
  }
  Session session;
};

TEST_F(SnapLine, ALineNearlyAlongAnEdgeBecomesParallelToIt) {
  const double t = std::tan(3 * M_PI / 180);
  const auto s = snap_line(session.model(), top(), 1, {-20, -10, 20}, {20, -10 + 40 * t, 20});
  EXPECT_EQ(s.alignment, "parallel");
  EXPECT_NEAR(s.angle_deg, 3, 1e-6);
  EXPECT_NEAR(angle_to_x(s), 0, 1e-9);
  EXPECT_NE(s.curve, 0);
  EXPECT_NE(s.decision.find("parallel to curve"), std::string::npos) << s.decision;
}

TEST_F(SnapLine, ALineNearlyAcrossAnEdgeBecomesPerpendicular) {
  const double t = std::tan(2 * M_PI / 180);
  const auto s = snap_line(session.model(), top(), 1, {0, -20, 20}, {40 * t, 20, 20});
  // Perpendicular to an x edge is parallel to a y edge: either names the same direction.
  EXPECT_NEAR(angle_to_x(s), 90, 1e-9);
  EXPECT_NEAR(s.angle_deg, 2, 1e-6);
}

TEST_F(SnapLine, ALineFarFromEveryEdgeIsKeptAndItIsExtendedThroughTheVolume) {
  const auto s = snap_line(session.model(), top(), 1, {-10, -10, 20}, {10, 10, 20});  // 45 degrees
  EXPECT_EQ(s.alignment, "none");
  EXPECT_NEAR(angle_to_x(s), 45, 1e-9);
  EXPECT_LT(s.a[0], -50);  // past the box on both sides
  EXPECT_GT(s.b[0], 50);
  EXPECT_EQ(s.a[2], 20);
}

TEST_F(SnapLine, WithSnappingOffTheLineKeepsItsDirection) {
  const double t = std::tan(3 * M_PI / 180);
  const auto s = snap_line(session.model(), top(), 1, {-20, -10, 20}, {20, -10 + 40 * t, 20}, {}, false);
  EXPECT_EQ(s.alignment, "none");
  EXPECT_NEAR(angle_to_x(s), 3, 1e-9);
}

// The top face's edges run along y = -30 and y = 30 (and x = +-50); its corners are vertices.
double distance_to_line(const LineSnap& s, const std::array<double, 3>& p) {
  const double dx = s.b[0] - s.a[0], dy = s.b[1] - s.a[1];
  return std::abs(dx * (p[1] - s.a[1]) - dy * (p[0] - s.a[0])) / std::hypot(dx, dy);
}

TEST_F(SnapLine, ALineWithinTheOverlapToleranceOfAnEdgeIsLaidOnIt) {
  const SnapTolerances tol{5, 2, 8, 0};
  const auto s = snap_line(session.model(), top(), 1, {-20, -29, 20}, {20, -29.2, 20}, tol);
  EXPECT_EQ(s.alignment, "overlap");
  EXPECT_NEAR(s.a[1], -30, 1e-9);
  EXPECT_NEAR(s.b[1], -30, 1e-9);
  EXPECT_NEAR(s.distance, 0.9, 0.01);
  EXPECT_NE(s.decision.find("laid on curve"), std::string::npos) << s.decision;
}

TEST_F(SnapLine, ALineBetweenTheOverlapAndOffsetTolerancesIsOffsetFromTheEdge) {
  const SnapTolerances tol{5, 2, 8, 0};
  const auto s = snap_line(session.model(), top(), 1, {-20, -25, 20}, {20, -25.3, 20}, tol);
  EXPECT_EQ(s.alignment, "offset");
  EXPECT_NEAR(s.a[1], -25.15, 1e-9);  // parallel, through the drawn midpoint
  EXPECT_NEAR(s.b[1], -25.15, 1e-9);
  EXPECT_NEAR(s.distance, 4.85, 1e-9);
  // Farther than the offset tolerance it is only made parallel.
  EXPECT_EQ(snap_line(session.model(), top(), 1, {-20, -15, 20}, {20, -15.3, 20}, tol).alignment, "parallel");
}

TEST_F(SnapLine, AnEndNearAVertexMovesTheLineThroughIt) {
  const SnapTolerances tol{5, 0, 0, 3};
  const auto s = snap_line(session.model(), top(), 1, {-48.5, -28.8, 20}, {10, 20, 20}, tol);
  EXPECT_NE(s.vertex, 0);
  EXPECT_NEAR(distance_to_line(s, {-50, -30, 20}), 0, 1e-9);
  EXPECT_NE(s.decision.find("through vertex"), std::string::npos) << s.decision;
  // Too far from every corner: left where it was drawn.
  EXPECT_EQ(snap_line(session.model(), top(), 1, {-40, -20, 20}, {10, 20, 20}, tol).vertex, 0);
}

TEST_F(SnapLine, ExtraCandidatesSuchAsMedialTouchingCurvesAreSnappedToo) {
  const SnapTolerances tol{5, 2, 8, 0};
  const std::vector<SnapCandidate> touching{{"touching site of surface 3", {-40, 10, 20}, {40, 10, 20}, {}}};
  const auto s = snap_line(session.model(), top(), 1, {-20, 11, 20}, {20, 11.1, 20}, tol, true, touching);
  EXPECT_EQ(s.alignment, "overlap");
  EXPECT_EQ(s.candidate, "touching site of surface 3");
  EXPECT_EQ(s.curve, 0);
  EXPECT_NEAR(s.a[1], 10, 1e-9);
}

TEST_F(SnapLine, WithTheIndexTheCurvesOfACoplanarNeighbourAreCandidatesToo) {
  // Cut at x = 0, then only the right half at y = 10: the right top faces have an edge along
  // y = 10 that the left top face does not.
  session.execute("webcut volume 1 with plane xplane");
  const int right = volume_of_surface(session.model(), surface_nearest(session.model(), {40, 0, 20}).id);
  session.execute("webcut volume " + std::to_string(right) + " with plane yplane offset 10");
  const int left_top = surface_nearest(session.model(), {-20, 0, 20}).id;
  const int left = volume_of_surface(session.model(), left_top);
  const SnapTolerances tol{5, 2, 8, 0};
  const SnapIndex index(session.model());
  const auto s = snap_line(session.model(), left_top, left, {-40, 10.5, 20}, {-5, 10.6, 20}, tol, true, {}, &index);
  EXPECT_EQ(s.alignment, "overlap") << s.decision;
  EXPECT_NEAR(s.a[1], 10, 1e-9);
  // The surface's own curves alone are 19.5 away: only made parallel.
  EXPECT_EQ(snap_line(session.model(), left_top, left, {-40, 10.5, 20}, {-5, 10.6, 20}, tol).alignment, "parallel");
}

TEST_F(SnapLine, NamesAnUnknownSurface) {
  EXPECT_THROW(snap_line(session.model(), 999, 1, {0, 0, 20}, {1, 0, 20}), ModelError);
  EXPECT_THROW(snap_line(session.model(), top(), 1, {0, 0, 20}, {0, 0, 20}), ModelError);
}

}  // namespace
}  // namespace hexpen::core
