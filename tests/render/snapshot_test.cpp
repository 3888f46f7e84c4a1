// Needs an OpenGL 3.3 context: scripts/test runs it under xvfb-run (Mesa llvmpipe).
#include "render/snapshot.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/tessellate.hpp"
#include "core/two_hole_block.hpp"
#include "render/render_error.hpp"

namespace hexpen::render {
namespace {

bool is_background(const Image& img, int x, int y) {
  const auto* p = img.pixel(x, y);
  return p[0] > 240 && p[1] > 240 && p[2] > 240;
}

TEST(Snapshot, DrawsTheModelInTheMiddleOnAPlainBackground) {
  Image img = snapshot(core::make_two_hole_block(), {320, 240, 30, 25});
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  EXPECT_TRUE(is_background(img, 0, 0));
  EXPECT_TRUE(is_background(img, 319, 239));
  // The block fills the centre; the z hole is at x = 25, so the centre pixel is solid.
  EXPECT_FALSE(is_background(img, 160, 120));
  int covered = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) covered += !is_background(img, x, y);
  EXPECT_GT(covered, img.width * img.height / 5);
}

TEST(Snapshot, WritesAPng) {
  Image img = snapshot(core::make_two_hole_block(), {64, 48, 30, 25});
  auto path = std::filesystem::temp_directory_path() / "hexpen_snapshot_test.png";
  write_png(img, path.string());
  EXPECT_GT(std::filesystem::file_size(path), 100u);
  std::filesystem::remove(path);
  EXPECT_THROW(write_png(img, "/nonexistent/dir/x.png"), RenderError);
}

TEST(Snapshot, RejectsAnImpossibleSize) {
  EXPECT_THROW(snapshot(core::make_two_hole_block(), {0, 10, 0, 0}), RenderError);
}

int pixels_like(const Image& img, bool (*like)(const std::uint8_t*)) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += like(img.pixel(x, y));
  return n;
}

TEST(Snapshot, DrawsInkOverTheModel) {
  Scene scene = model_scene(core::tessellate(core::make_two_hole_block()));
  std::vector<FlatVertex> ink;
  InkStyle style;
  style.rgba = {1, 0, 1, 1};  // magenta: nowhere else in the picture
  append_ink_ribbon({{40, 40, 0.2f}, {160, 100, 0.6f}, {280, 200, 1.0f}}, style, ink);
  const Image img = snapshot(scene, ink, {320, 240, 30, 25});
  const int magenta = pixels_like(img, [](const std::uint8_t* p) { return p[0] > 230 && p[1] < 30 && p[2] > 230; });
  EXPECT_GT(magenta, 300);  // a 320 px stroke 1.8 to 5 px wide
  const auto* mid = img.pixel(160, 100);
  EXPECT_TRUE(mid[0] > 230 && mid[1] < 30 && mid[2] > 230);
}

TEST(Snapshot, DrawsAMeshInQualityColours) {
  // A 2x2x2 grid of unit hexes, one of them sheared so it is poor (red), the rest perfect (green).
  core::HexMesh m;
  for (int x = 0; x <= 2; ++x)
    for (int y = 0; y <= 2; ++y)
      for (int z = 0; z <= 2; ++z) m.nodes.push_back({double(x), double(y), double(z)});
  auto n = [](int x, int y, int z) { return x * 9 + y * 3 + z; };
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z)
        m.hexes.push_back({n(x, y, z), n(x + 1, y, z), n(x + 1, y + 1, z), n(x, y + 1, z), n(x, y, z + 1),
                           n(x + 1, y, z + 1), n(x + 1, y + 1, z + 1), n(x, y + 1, z + 1)});
  std::vector<double> sj(m.hexes.size(), 1.0);
  sj[0] = 0.1;
  std::vector<FlatVertex> histogram;
  append_quality_histogram(sj, 0, 180, 100, 60, histogram);
  const Image img = snapshot(mesh_scene(m, sj), histogram, {320, 240, 30, 25});
  const int green = pixels_like(img, [](const std::uint8_t* p) { return p[1] > 2 * p[0] && p[1] > 2 * p[2]; });
  const int red = pixels_like(img, [](const std::uint8_t* p) { return p[0] > 2 * p[1] && p[0] > 2 * p[2]; });
  EXPECT_GT(green, 5000);
  EXPECT_GT(red, 50);  // the poor hex's faces and its histogram bar
}

}  // namespace
}  // namespace hexpen::render
