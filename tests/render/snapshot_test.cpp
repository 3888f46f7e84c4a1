// Needs an OpenGL 3.3 context: scripts/test runs it under xvfb-run (Mesa llvmpipe).
#include "render/snapshot.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/two_hole_block.hpp"
#include "render/render_error.hpp"

namespace hexpen::render {
namespace {

bool is_background(const Image& img, int x, int y) {
  const auto* p = img.pixel(x, y);
  return p[0] > 240 && p[1] > 240 && p[2] > 240;
}

TEST(Snapshot, DrawsTheModelInTheMiddleOnAPlainBackground) {
  Image img = snapshot(core::make_two_hole_block(), {320, 240, 30, 25, {}});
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
  Image img = snapshot(core::make_two_hole_block(), {64, 48, 30, 25, {}});
  auto path = std::filesystem::temp_directory_path() / "hexpen_snapshot_test.png";
  write_png(img, path.string());
  EXPECT_GT(std::filesystem::file_size(path), 100u);
  std::filesystem::remove(path);
  EXPECT_THROW(write_png(img, "/nonexistent/dir/x.png"), RenderError);
}

TEST(Snapshot, RejectsAnImpossibleSize) {
  EXPECT_THROW(snapshot(core::make_two_hole_block(), {0, 10, 0, 0, {}}), RenderError);
}

}  // namespace
}  // namespace hexpen::render
