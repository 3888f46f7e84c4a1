// Sweepable groups and junction kinds from the medial object's topology alone: medial objects
// written out by hand, as seed 000's figures draw them.
#include "core/medial_grouping.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hexpen::core {
namespace {

MedialSheetInfo sheet(const std::string& a, const std::string& b, double area, bool flap = false) {
  MedialSheetInfo s;
  s.entity_a = a, s.entity_b = b, s.area = area, s.flap = flap;
  return s;
}

MedialCurveInfo curve(std::vector<int> sheets) {
  MedialCurveInfo c;
  c.sheets = std::move(sheets);
  c.valence = int(c.sheets.size());
  return c;
}

// Three fins around one junction (seed 000, Figs. 8 and 10): each fin's sheet is bounded by the
// junction and by the curves where it meets its flaps.
MedialSummary three_fins(int sides_per_fin) {
  MedialSummary m;
  for (int f = 0; f < 3; ++f) m.sheets.push_back(sheet("surface " + std::to_string(2 * f + 1), "surface " + std::to_string(2 * f + 2), 10 - f));
  m.curves.push_back(curve({0, 1, 2}));  // the junction
  for (int f = 0; f < 3; ++f)
    for (int k = 1; k < sides_per_fin; ++k) {
      m.sheets.push_back(sheet("surface " + std::to_string(10 + f), "surface " + std::to_string(20 + k), 1, true));
      m.curves.push_back(curve({f, int(m.sheets.size()) - 1}));
      m.curves.back().valence = 3;  // a flap's end: the fin's sheet and two flaps
    }
  return m;
}

TEST(MedialGrouping, FourSidedSheetsAroundAJunctionAreOneRegionSweptAlongIt) {
  auto m = three_fins(4);
  group_medial_sheets(m);
  for (int f = 0; f < 3; ++f) EXPECT_EQ(m.sheets[f].sides, 4);
  ASSERT_EQ(m.groups.size(), 1u);
  EXPECT_EQ(m.groups[0].kind, "non_manifold");
  EXPECT_EQ(m.groups[0].sheets.size(), 3u);
  EXPECT_EQ(m.groups[0].n_junctions, (std::vector<int>{0}));
  ASSERT_EQ(m.junctions.size(), 1u);
  EXPECT_EQ(m.junctions[0].kind, 'N');
  EXPECT_EQ(m.junctions[0].curve, 0);
}

TEST(MedialGrouping, TwoSidedSheetsAroundAJunctionStayApartSplitByAnMJunction) {
  auto m = three_fins(2);  // no linking surfaces: not sweepable along the junction
  group_medial_sheets(m);
  ASSERT_EQ(m.groups.size(), 3u);
  for (const auto& g : m.groups) EXPECT_EQ(g.kind, "two_manifold");
  ASSERT_EQ(m.junctions.size(), 1u);
  EXPECT_EQ(m.junctions[0].kind, 'M');
  EXPECT_EQ(m.junctions[0].groups, (std::vector<int>{1, 2, 3}));
}

TEST(MedialGrouping, ValenceTwoCurvesJoinSheetsLargestFirst) {
  MedialSummary m;
  m.sheets = {sheet("surface 1", "surface 2", 1), sheet("surface 2", "surface 3", 5), sheet("surface 1", "surface 4", 2, true)};
  m.curves = {curve({0, 1}), curve({1, 2})};
  group_medial_sheets(m);
  ASSERT_EQ(m.groups.size(), 1u);  // the flap stays out
  EXPECT_EQ(m.groups[0].sheets, (std::vector<int>{1, 0}));
  EXPECT_TRUE(m.junctions.empty());
  // The largest sheet's surface "surface 2" is a source; the sheet beyond shares it, so its own
  // other side "surface 1" is a target.
  EXPECT_EQ(m.groups[0].source_faces, (std::vector<std::string>{"surface 2"}));
  EXPECT_EQ(m.groups[0].target_faces, (std::vector<std::string>{"surface 3", "surface 1"}));
}

// A block with a hole along y (surface 7) beside a hole along z (surface 8), as the medial
// object draws it: round the y hole, sheets to the top (3), the bottom (5) and the end (6),
// meeting where the block's corner flaps end; round the z hole, sheets to the sides 1, 2 and 4;
// between the holes, the sheet from one to the other. Faces 2 and 4 (y = 0, y = 60) are the y
// hole's ends, 5 and 3 (z = 0, z = 40) the z hole's.
MedialSummary block_with_crossing_holes() {
  MedialSummary m;
  m.sheets = {sheet("surface 3", "surface 7", 6), sheet("surface 5", "surface 7", 6), sheet("surface 6", "surface 7", 5),
              sheet("surface 1", "surface 8", 6), sheet("surface 2", "surface 8", 5), sheet("surface 4", "surface 8", 5),
              sheet("surface 7", "surface 8", 4),
              sheet("surface 3", "surface 6", 1, true), sheet("surface 5", "surface 6", 1, true),
              sheet("surface 1", "surface 2", 1, true), sheet("surface 1", "surface 4", 1, true),
              sheet("surface 3", "surface 8", 1, true), sheet("surface 2", "surface 7", 1, true)};
  auto add = [&](std::vector<int> sheets, std::vector<std::string> entities) {
    m.curves.push_back(curve(std::move(sheets)));
    m.curves.back().entities = std::move(entities);
  };
  add({0, 2, 7}, {"surface 3", "surface 6", "surface 7", "surface 2", "surface 4"});  // the corner flaps' ends
  add({1, 2, 8}, {"surface 5", "surface 6", "surface 7", "surface 2", "surface 4"});
  add({3, 4, 9}, {"surface 1", "surface 2", "surface 8", "surface 5", "surface 3"});
  add({3, 5, 10}, {"surface 1", "surface 4", "surface 8", "surface 5", "surface 3"});
  add({0, 6, 11}, {"surface 3", "surface 7", "surface 8"});  // where the sheet between the holes meets them
  add({4, 6, 12}, {"surface 2", "surface 7", "surface 8"});
  return m;
}

SurfaceRuns block_runs() {
  using K = SurfaceRun::Kind;
  return {{"surface 1", {K::Plane, {1, 0, 0}}},  {"surface 6", {K::Plane, {-1, 0, 0}}},
          {"surface 2", {K::Plane, {0, -1, 0}}}, {"surface 4", {K::Plane, {0, 1, 0}}},
          {"surface 5", {K::Plane, {0, 0, -1}}}, {"surface 3", {K::Plane, {0, 0, 1}}},
          {"surface 7", {K::Cylinder, {0, 1, 0}}}, {"surface 8", {K::Cylinder, {0, 0, 1}}}};
}

TEST(MedialGrouping, SheetsRoundAHoleJoinWhereFlapsMeetThemAndSweepAlongItsAxis) {
  auto m = block_with_crossing_holes();
  group_medial_sheets(m, block_runs());
  ASSERT_EQ(m.groups.size(), 3u);  // round the y hole, round the z hole, and the sheet between
  EXPECT_EQ(m.groups[0].sheets, (std::vector<int>{0, 2, 1}));
  EXPECT_TRUE(m.groups[0].round_a_feature);
  EXPECT_EQ(m.groups[0].source_faces, (std::vector<std::string>{"surface 2"}));  // from y = 0
  EXPECT_EQ(m.groups[0].target_faces, (std::vector<std::string>{"surface 4"}));  // to y = 60
  EXPECT_NEAR(std::abs(m.groups[0].sweep_direction[1]), 1, 1e-12);
  EXPECT_EQ(m.groups[1].sheets, (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(m.groups[1].source_faces, (std::vector<std::string>{"surface 5"}));
  EXPECT_EQ(m.groups[1].target_faces, (std::vector<std::string>{"surface 3"}));
  // The sheet between the holes runs along neither axis: its own group, split off by M-junctions.
  EXPECT_EQ(m.groups[2].sheets, (std::vector<int>{6}));
  EXPECT_FALSE(m.groups[2].round_a_feature);
  ASSERT_EQ(m.junctions.size(), 2u);
  for (const auto& j : m.junctions) EXPECT_EQ(j.kind, 'M');
}

TEST(MedialGrouping, WithoutTheSurfacesOnlySmoothCurvesJoin) {
  auto m = block_with_crossing_holes();
  group_medial_sheets(m);
  EXPECT_EQ(m.groups.size(), 7u);
  for (const auto& g : m.groups) EXPECT_FALSE(g.round_a_feature);
}

TEST(MedialGrouping, SurfacesRunAlongOneDirectionOrNone) {
  const auto runs = block_runs();
  const auto y = common_run(runs, {"surface 3", "surface 6", "surface 7"});
  ASSERT_TRUE(y);
  EXPECT_NEAR(std::abs((*y)[1]), 1, 1e-12);
  const auto x = common_run(runs, {"surface 3", "surface 4"});  // two planes: along their line
  ASSERT_TRUE(x);
  EXPECT_NEAR(std::abs((*x)[0]), 1, 1e-12);
  EXPECT_FALSE(common_run(runs, {"surface 7", "surface 8"}));  // crossing axes
  EXPECT_FALSE(common_run(runs, {"surface 3", "surface 5"}));  // parallel planes: a whole plane of directions
  EXPECT_FALSE(common_run(runs, {"surface 2", "surface 7"}));  // a plane across the axis
  EXPECT_FALSE(common_run(runs, {"surface 3", "curve 9"}));    // a concave curve defines it
}

}  // namespace
}  // namespace hexpen::core
