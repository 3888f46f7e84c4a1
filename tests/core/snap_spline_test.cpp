#include "core/snap_spline.hpp"

#include <gtest/gtest.h>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <GeomAPI_PointsToBSpline.hxx>
#include <Geom_BSplineCurve.hxx>
#include <TColgp_Array1OfPnt.hxx>

#include <cmath>

#include "core/model_impl.hpp"

namespace hexpen::core {
namespace {

// A slab 10 thick whose front side is a B-spline wave: y = 3 sin(x pi / 25) for x in 0..100,
// closed by straight sides to y = 40.
Model wavy_slab() {
  TColgp_Array1OfPnt wave(1, 21);
  for (int i = 0; i <= 20; ++i) wave.SetValue(i + 1, gp_Pnt(5.0 * i, 3 * std::sin(5.0 * i * M_PI / 25), 10));
  const TopoDS_Edge front = BRepBuilderAPI_MakeEdge(GeomAPI_PointsToBSpline(wave).Curve()).Edge();
  BRepBuilderAPI_MakeWire wire(front);
  wire.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(100, 0, 10), gp_Pnt(100, 40, 10)).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(100, 40, 10), gp_Pnt(0, 40, 10)).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 40, 10), gp_Pnt(0, 0, 10)).Edge());
  const TopoDS_Face top = BRepBuilderAPI_MakeFace(wire.Wire(), true).Face();
  return model_from_shape(BRepPrimAPI_MakePrism(top, gp_Vec(0, 0, -10)).Shape());
}

std::vector<std::array<double, 3>> drawn_wave(double offset, double x0, double x1) {
  std::vector<std::array<double, 3>> s;
  for (int i = 0; i <= 30; ++i) {
    const double x = x0 + (x1 - x0) * i / 30;
    s.push_back({x, 3 * std::sin(x * M_PI / 25) + offset + 0.1 * std::sin(i), 10});
  }
  return s;
}

TEST(SnapSpline, AStrokeAlongABSplineEdgeIsLaidOnItBetweenItsEnds) {
  const Model slab = wavy_slab();
  const SnapIndex index(slab);
  const SnapTolerances tol{5, 1.5, 6, 0};
  const auto s = snap_spline(index, drawn_wave(0.8, 20, 70), tol);
  ASSERT_EQ(s.alignment, "overlap") << s.decision;
  EXPECT_NE(s.curve, 0);
  EXPECT_NEAR(s.distance, 0.8, 0.15);
  EXPECT_NEAR(s.points.front()[0], 20, 0.6);  // trimmed to where it was drawn
  EXPECT_NEAR(s.points.back()[0], 70, 0.6);
  for (const auto& p : s.points) EXPECT_NEAR(p[1], 3 * std::sin(p[0] * M_PI / 25), 0.05) << p[0];
  // Drawn the other way, it runs the other way.
  const auto back = snap_spline(index, drawn_wave(0.8, 70, 20), tol);
  EXPECT_NEAR(back.points.front()[0], 70, 0.6);
}

TEST(SnapSpline, AMedialTouchingSiteIsACandidateToo) {
  const Model slab = wavy_slab();
  const SnapIndex index(slab);
  const SnapTolerances tol{5, 1.5, 6, 0};
  // A touching site as the viewer passes it: a polyline across the top face, y = 20 + x / 10.
  SnapCandidate site{"the touching site on surface 3", {10, 21, 10}, {90, 29, 10}, {}};
  for (int x = 10; x <= 90; x += 5) site.points.push_back({double(x), 20 + x / 10.0, 10});
  std::vector<std::array<double, 3>> stroke;
  for (int i = 0; i <= 20; ++i) stroke.push_back({30 + 2.0 * i, 20.6 + (30 + 2.0 * i) / 10 + 0.2 * std::sin(i), 10});
  const auto s = snap_spline(index, stroke, tol, true, {site});
  ASSERT_EQ(s.alignment, "overlap") << s.decision;
  EXPECT_EQ(s.candidate, "the touching site on surface 3");
  EXPECT_EQ(s.curve, 0);
  EXPECT_NEAR(s.points.front()[0], 30, 0.7);
  EXPECT_NEAR(s.points.front()[1], 23, 0.1);
  EXPECT_NEAR(s.points.back()[0], 70, 0.7);
}

// The distance from p to the wave y = 3 sin(x pi / 25) in the plane z = 10.
double distance_to_wave(const std::array<double, 3>& p) {
  double best = 1e300;
  for (double x = 0; x <= 100; x += 0.01) best = std::min(best, std::hypot(p[0] - x, p[1] - 3 * std::sin(x * M_PI / 25)));
  return std::hypot(best, p[2] - 10);
}

TEST(SnapSpline, BetweenTheOverlapAndOffsetTolerancesItIsMadeParallelToTheCurve) {
  const Model slab = wavy_slab();
  const SnapIndex index(slab);
  const SnapTolerances tol{5, 1.5, 6, 0};
  const auto s = snap_spline(index, drawn_wave(4, 20, 70), tol);
  ASSERT_EQ(s.alignment, "offset") << s.decision;
  EXPECT_NE(s.curve, 0);
  EXPECT_NEAR(s.distance, 3.8, 0.3);  // 4 across the wave is a little less along its normal
  EXPECT_GT(s.points.size(), 5u);
  for (const auto& p : s.points) {
    EXPECT_NEAR(distance_to_wave(p), s.distance, 0.05) << p[0];  // parallel: the same distance all along
    EXPECT_GT(p[1], 3 * std::sin(p[0] * M_PI / 25));             // on the side it was drawn
    EXPECT_NEAR(p[2], 10, 1e-9);                                 // in the surface drawn on
  }
  // Drawn on the other side, it goes there.
  const auto below = snap_spline(index, drawn_wave(-4, 20, 70), tol);
  ASSERT_EQ(below.alignment, "offset") << below.decision;
  for (const auto& p : below.points) EXPECT_LT(p[1], 3 * std::sin(p[0] * M_PI / 25));
}

TEST(SnapSpline, FartherThanTheOffsetToleranceOrWithSnappingOffItIsKept) {
  const Model slab = wavy_slab();
  const SnapIndex index(slab);
  const SnapTolerances tol{5, 1.5, 6, 0};
  EXPECT_EQ(snap_spline(index, drawn_wave(8, 20, 70), tol).alignment, "none");
  EXPECT_EQ(snap_spline(index, drawn_wave(4, 20, 70), SnapTolerances{5, 1.5, 0, 0}).alignment, "none");
  EXPECT_EQ(snap_spline(index, drawn_wave(0.8, 20, 70), tol, false).alignment, "none");
  EXPECT_NE(snap_spline(index, {{0, 0, 0}}, tol).decision.find("no snap"), std::string::npos);
  EXPECT_NE(snap_spline(index, {{0, 0, 0}, {NAN, 0, 0}}, tol).decision.find("no snap"), std::string::npos);
}

}  // namespace
}  // namespace hexpen::core
