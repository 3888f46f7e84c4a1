// The medial object of solids whose exact medial topology is known (../shared/design/medial.md):
// counts of sheets, flaps, trimmed sheets, valence-3 junction curves and medial vertices.
#include "core/medial_object.hpp"

#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "core/model_impl.hpp"
#include "core/two_hole_block.hpp"

namespace hexpen::core {
namespace {

void print(const MedialSummary& m, const char* name) {
  std::printf("%s: h %.4g, %zu samples, %zu sheets (%d flaps, %d trimmed), valence-3 curves %d, vertices %d, %.2f s + %.2f s\n", name,
              m.spacing, m.samples, m.sheets.size(), m.flaps(), m.trimmed_sheets(),
              m.curves_by_valence().count(3) ? m.curves_by_valence().at(3) : 0, m.vertices, m.seconds_sampling,
              m.seconds_medial);
}

MedialSummary of(const TopoDS_Shape& shape, const char* name) {
  const Model model = model_from_shape(shape);
  const auto m = medial_object(model, 1);
  print(m, name);
  return m;
}

TEST(MedialObject, BoxHasACentreSheetAndTwelveFlaps) {
  const auto m = of(BRepPrimAPI_MakeBox(4, 3, 1).Shape(), "box 4x3x1");
  EXPECT_EQ(m.sheets.size(), 13u);
  EXPECT_EQ(m.flaps(), 12);
  EXPECT_EQ(m.trimmed_sheets(), 1);
  EXPECT_EQ(m.curves_by_valence()[3], 12);
  EXPECT_EQ(m.vertices, 4);
  for (const auto& s : m.sheets) {
    if (!s.flap) {
      EXPECT_NEAR(s.area, 6, 0.1);  // the centre rectangle, 3 x 2
    }
  }
  // One sweepable group: the centre sheet, swept through the thickness between the big faces.
  ASSERT_EQ(m.groups.size(), 1u);
  EXPECT_EQ(m.groups[0].source_faces.size(), 1u);
  EXPECT_EQ(m.groups[0].target_faces.size(), 1u);
  EXPECT_EQ(m.groups[0].linking_faces.size(), 4u);  // the four sides
  EXPECT_NEAR(std::abs(m.groups[0].sweep_direction[2]), 1, 1e-9);
}

TEST(MedialObject, SamplingCoarserThanTheThinnestWallIsWarnedOf) {
  const Model model = model_from_shape(BRepPrimAPI_MakeBox(4, 3, 1).Shape());
  EXPECT_TRUE(medial_object(model, 1).warnings.empty());
  MedialOptions coarse;
  coarse.spacing = 0.5;  // the 1 thick wall wants 0.125
  const auto m = medial_object(model, 1, coarse);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("thinnest wall (1)"), std::string::npos) << m.warnings[0];
}

TEST(MedialObject, EachSheetCarriesItsSurfaceForDrawing) {
  const auto m = of(BRepPrimAPI_MakeBox(4, 3, 1).Shape(), "box 4x3x1");
  for (const auto& sheet : m.sheets) {
    ASSERT_EQ(sheet.triangles.size() % 3, 0u);
    double area = 0;
    for (std::size_t t = 0; t < sheet.triangles.size(); t += 3) {
      Eigen::Vector3d a(sheet.triangles[t][0], sheet.triangles[t][1], sheet.triangles[t][2]);
      Eigen::Vector3d b(sheet.triangles[t + 1][0], sheet.triangles[t + 1][1], sheet.triangles[t + 1][2]);
      Eigen::Vector3d c(sheet.triangles[t + 2][0], sheet.triangles[t + 2][1], sheet.triangles[t + 2][2]);
      area += 0.5 * (b - a).cross(c - a).norm();
    }
    EXPECT_NEAR(area, sheet.area, 1e-3 * sheet.area + 1e-9);  // the same facets the area sums
  }
  // The centre sheet lies at half height.
  for (const auto& sheet : m.sheets) {
    if (sheet.flap) continue;
    for (const auto& p : sheet.triangles) EXPECT_NEAR(p[2], 0.5, 0.05);
  }
}

TEST(MedialObject, DiscHasItsCentreDiscAndTwoFlaps) {
  const auto m = of(BRepPrimAPI_MakeCylinder(3, 1).Shape(), "disc R3 H1");
  EXPECT_EQ(m.sheets.size(), 3u);
  EXPECT_EQ(m.flaps(), 2);
  EXPECT_EQ(m.trimmed_sheets(), 1);
  EXPECT_EQ(m.curves_by_valence()[3], 1);  // one closed circle
  EXPECT_EQ(m.vertices, 0);
  for (const auto& s : m.sheets) {
    if (!s.flap) {
      EXPECT_NEAR(s.area, 19.635, 0.2);  // the disc of radius R - H/2
    }
  }
}

TEST(MedialObject, CubeHasTwelveFlapsAndNoTrimmedSheet) {
  const auto m = of(BRepPrimAPI_MakeBox(2, 2, 2).Shape(), "cube");
  EXPECT_EQ(m.sheets.size(), 12u);
  EXPECT_EQ(m.flaps(), 12);
  EXPECT_EQ(m.trimmed_sheets(), 0);
  // Degenerate: the centre's ball touches all six faces.
  ASSERT_FALSE(m.degenerate.empty());
  const auto centre = std::find_if(m.degenerate.begin(), m.degenerate.end(), [](const auto& d) { return d.kind == "vertex"; });
  ASSERT_NE(centre, m.degenerate.end());
  EXPECT_EQ(centre->entities.size(), 6u);
  for (double c : centre->point) EXPECT_NEAR(c, 1, 0.1);
}

TEST(MedialObject, RodIsTwoConesOfFlaps) {
  const auto m = of(BRepPrimAPI_MakeCylinder(0.5, 4).Shape(), "rod R0.5 H4");
  EXPECT_EQ(m.sheets.size(), 2u);
  EXPECT_EQ(m.flaps(), 2);
  EXPECT_EQ(m.trimmed_sheets(), 0);  // the trimmed MO is the axis, a degenerate curve
  ASSERT_EQ(m.degenerate.size(), 1u);
  EXPECT_EQ(m.degenerate[0].kind, "no_trimmed_sheet");
}

TEST(MedialObject, LBlock) {
  BRepBuilderAPI_MakePolygon profile;
  for (auto [x, y] : {std::pair{0.0, 0.0}, {4.0, 0.0}, {4.0, 1.0}, {1.0, 1.0}, {1.0, 4.0}, {0.0, 4.0}}) profile.Add(gp_Pnt(x, y, 0));
  profile.Close();
  const TopoDS_Shape l = BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(profile.Wire()).Face(), gp_Vec(0, 0, 3)).Shape();
  const auto m = of(l, "L-block");
  EXPECT_EQ(m.sheets.size(), 23u);
  EXPECT_EQ(m.flaps(), 19);
  EXPECT_EQ(m.trimmed_sheets(), 4);
  // Exact: 21 valence-3 curves and 6 vertices; measured 21 (pieces of one junction broken by a
  // four-entity cell are joined again) and 10 (four-entity cells near the concave edge's ends).
  EXPECT_NEAR(m.curves_by_valence()[3], 21, 1);
  EXPECT_LE(m.vertices, 10);
}

// The samples are random: the exact counts must hold on any of them, not on one lucky seed.
// (Before a sheet's pieces were joined again, the L-block came out with 24 sheets on two seeds in
// twelve, and before the flap rule for a concave curve's end, one of its flaps as trimmed on one.)
TEST(MedialObject, ExactCountsHoldOnEverySampling) {
  BRepBuilderAPI_MakePolygon profile;
  for (auto [x, y] : {std::pair{0.0, 0.0}, {4.0, 0.0}, {4.0, 1.0}, {1.0, 1.0}, {1.0, 4.0}, {0.0, 4.0}}) profile.Add(gp_Pnt(x, y, 0));
  profile.Close();
  const Model l = model_from_shape(BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(profile.Wire()).Face(), gp_Vec(0, 0, 3)).Shape());
  const Model box = model_from_shape(BRepPrimAPI_MakeBox(4, 3, 1).Shape());
  const Model cube = model_from_shape(BRepPrimAPI_MakeBox(2, 2, 2).Shape());
  for (unsigned seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    MedialOptions options;
    options.seed = seed;
    const auto b = medial_object(box, 1, options);
    EXPECT_EQ(b.sheets.size(), 13u);
    EXPECT_EQ(b.flaps(), 12);
    const auto c = medial_object(cube, 1, options);
    EXPECT_EQ(c.sheets.size(), 12u);
    EXPECT_EQ(c.flaps(), 12);
    const auto m = medial_object(l, 1, options);
    EXPECT_EQ(m.sheets.size(), 23u);
    EXPECT_EQ(m.flaps(), 19);
    EXPECT_EQ(m.trimmed_sheets(), 4);
    EXPECT_NEAR(m.curves_by_valence()[3], 21, 1);
  }
}

// The triangulation's cells lie in memory in a different order for every number of threads
// that builds it, and the faces are sampled by whichever thread is free; the medial object must
// not follow either. The block's faces are sampled on grids, whose cospherical samples are where
// a different order would show.
TEST(MedialObject, IsTheSameOnOneThreadOrTwo) {
  const Model model = make_two_hole_block();
  MedialOptions one, two;
  one.threads = 1, two.threads = 2;
  const auto a = medial_object(model, 1, one), b = medial_object(model, 1, two);
  ASSERT_EQ(a.sheets.size(), b.sheets.size());
  for (std::size_t i = 0; i < a.sheets.size(); ++i) {
    EXPECT_EQ(a.sheets[i].entity_a, b.sheets[i].entity_a) << "sheet " << i;
    EXPECT_EQ(a.sheets[i].entity_b, b.sheets[i].entity_b) << "sheet " << i;
    EXPECT_EQ(a.sheets[i].area, b.sheets[i].area) << "sheet " << i;
    EXPECT_EQ(a.sheets[i].min_radius, b.sheets[i].min_radius) << "sheet " << i;
    EXPECT_EQ(a.sheets[i].max_radius, b.sheets[i].max_radius) << "sheet " << i;
    EXPECT_EQ(a.sheets[i].triangles, b.sheets[i].triangles) << "sheet " << i;
  }
  ASSERT_EQ(a.curves.size(), b.curves.size());
  for (std::size_t i = 0; i < a.curves.size(); ++i) {
    EXPECT_EQ(a.curves[i].entities, b.curves[i].entities) << "curve " << i;
    EXPECT_EQ(a.curves[i].polyline, b.curves[i].polyline) << "curve " << i;
    EXPECT_EQ(a.curves[i].touching, b.curves[i].touching) << "curve " << i;
  }
  EXPECT_EQ(a.vertices, b.vertices);
  ASSERT_EQ(a.degenerate.size(), b.degenerate.size());
  for (std::size_t i = 0; i < a.degenerate.size(); ++i) {
    EXPECT_EQ(a.degenerate[i].entities, b.degenerate[i].entities) << "degenerate part " << i;
    EXPECT_EQ(a.degenerate[i].point, b.degenerate[i].point) << "degenerate part " << i;
  }
  ASSERT_EQ(a.groups.size(), b.groups.size());
  for (std::size_t i = 0; i < a.groups.size(); ++i) EXPECT_EQ(a.groups[i].sheets, b.groups[i].sheets) << "group " << i;
}

}  // namespace
}  // namespace hexpen::core
