// The plain-data half of drawing: ink ribbons, quality colours, a mesh's boundary, the
// histogram. No GL needed.
#include "render/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/ink.hpp"

namespace hexpen::render {
namespace {

// Widest extent of the ribbon across a horizontal stroke at x, in pixels.
float ribbon_width_at(const std::vector<FlatVertex>& tris, float x) {
  float lo = 1e9f, hi = -1e9f;
  for (const auto& v : tris)
    if (std::abs(v.x - x) < 0.01f) lo = std::min(lo, v.y), hi = std::max(hi, v.y);
  return hi - lo;
}

TEST(Ink, TheRibbonIsWiderWhereThePenPressesHarder) {
  std::vector<FlatVertex> tris;
  InkStyle style;
  style.min_width = 1, style.max_width = 9;
  append_ink_ribbon({{10, 50, 0.0f}, {20, 50, 0.5f}, {30, 50, 1.0f}}, style, tris);
  EXPECT_EQ(tris.size() % 3, 0u);
  EXPECT_NEAR(ribbon_width_at(tris, 10), 1.0f, 1e-4f);
  EXPECT_NEAR(ribbon_width_at(tris, 20), 5.0f, 1e-4f);
  EXPECT_NEAR(ribbon_width_at(tris, 30), 9.0f, 1e-4f);
}

TEST(Ink, BadSamplesDrawNothingAndDoNotCrash) {
  std::vector<FlatVertex> tris;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  append_ink_ribbon({}, {}, tris);
  EXPECT_TRUE(tris.empty());
  append_ink_ribbon({{nan, 1, 1}, {5, 5, nan}, {5, 5, 2.0f}}, {}, tris);  // repeated point, pressure out of range
  for (const auto& v : tris) EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
}

TEST(QualityColour, RedForInvertedYellowForHalfGreenForPerfect) {
  const auto bad = quality_colour(-1), half = quality_colour(0.5), good = quality_colour(1);
  EXPECT_GT(bad[0], 0.8f);
  EXPECT_LT(bad[1], 0.2f);
  EXPECT_GT(half[0], 0.8f);
  EXPECT_GT(half[1], 0.8f);
  EXPECT_LT(good[0], 0.2f);
  EXPECT_GT(good[1], 0.8f);
  EXPECT_EQ(quality_colour(std::nan("")), bad);
}

// Two unit hexes side by side along x: 12 faces, 2 of them the same inner face.
core::HexMesh two_hexes() {
  core::HexMesh m;
  for (int x = 0; x <= 2; ++x)
    for (int y = 0; y <= 1; ++y)
      for (int z = 0; z <= 1; ++z) m.nodes.push_back({double(x), double(y), double(z)});
  auto n = [](int x, int y, int z) { return x * 4 + y * 2 + z; };
  for (int x = 0; x < 2; ++x)
    m.hexes.push_back({n(x, 0, 0), n(x + 1, 0, 0), n(x + 1, 1, 0), n(x, 1, 0), n(x, 0, 1), n(x + 1, 0, 1),
                       n(x + 1, 1, 1), n(x, 1, 1)});
  return m;
}

TEST(MeshScene, DrawsTheBoundaryFacesInTheirHexesQualityColours) {
  const Scene scene = mesh_scene(two_hexes(), {1.0, 0.0});
  EXPECT_EQ(scene.triangles.triangles.size(), 2u * 10);  // 10 boundary quads, the inner one left out
  EXPECT_EQ(scene.lines.size(), 10u);
  int red = 0, green = 0;
  for (const auto& c : scene.triangle_colours) (c[0] > c[1] ? red : green)++;
  EXPECT_EQ(red, 10);
  EXPECT_EQ(green, 10);
  // Normals point out of the mesh: the x = 0 face's normal is -x.
  for (std::size_t t = 0; t < scene.triangles.triangles.size(); ++t) {
    const auto& tri = scene.triangles.triangles[t];
    bool on_x0 = true;
    for (auto i : tri) on_x0 = on_x0 && scene.triangles.positions[i][0] == 0.0f;
    if (on_x0) {
      EXPECT_FLOAT_EQ(scene.triangles.normals[tri[0]][0], -1.0f);
    }
  }
}

TEST(Histogram, TheTallestBinFillsTheBox) {
  std::vector<FlatVertex> tris;
  append_quality_histogram({0.95, 0.97, 0.99, 0.55}, 0, 0, 100, 50, tris);
  ASSERT_EQ(tris.size(), 6u * 11);  // the box and ten bars
  float top_of_last = 1e9f, top_of_sixth = 1e9f;
  for (std::size_t v = 6 * 10; v < 6 * 11; ++v) top_of_last = std::min(top_of_last, tris[v].y);
  for (std::size_t v = 6 * 6; v < 6 * 7; ++v) top_of_sixth = std::min(top_of_sixth, tris[v].y);
  EXPECT_FLOAT_EQ(top_of_last, 0.0f);
  EXPECT_NEAR(top_of_sixth, 50.0f - 50.0f / 3, 1e-4f);
}

TEST(SheetOutline, BothEndsOfTheSweepAndItsRulings) {
  Scene scene;
  add_sheet_outline({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0, 0, -1}, 5, {1, 0.5f, 0}, scene);
  ASSERT_GE(scene.top_lines.size(), 4u);
  EXPECT_FLOAT_EQ(scene.top_lines[1].points[0][2], -5.0f);
}

}  // namespace
}  // namespace hexpen::render
