// Sweepable groups and junction kinds from the medial object's topology alone: medial objects
// written out by hand, as seed 000's figures draw them.
#include "core/medial_grouping.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hexpen::core
