// The sweep-verdict colours of `hexpen snapshot --regions` (no OpenGL needed to choose them).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/cad_io.hpp"
#include "core/session.hpp"
#include "core/two_hole_block.hpp"
#include "render/snapshot.hpp"

namespace hexpen::render {
namespace {

TEST(SweepRegions, TheUncutBlockIsGreyAndEachHalfShowsItsSourceTargetAndLinkingFaces) {
  const auto uncut = sweep_region_colours(core::make_two_hole_block());
  std::set<std::array<float, 3>> uncut_colours;
  for (const auto& [id, c] : uncut) uncut_colours.insert(c);
  EXPECT_EQ(uncut_colours.size(), 1u);  // all one grey: it cannot be swept

  const auto step = std::filesystem::temp_directory_path() / "hexpen_regions_block.step";
  core::export_step(core::make_two_hole_block(), step.string());
  core::Session s;
  s.execute("import \"" + step.string() + "\"");
  s.execute("webcut volume 1 with plane xplane offset 50");
  s.execute("merge volume all");
  std::filesystem::remove(step);
  std::map<std::array<float, 3>, int> count;
  for (const auto& [id, c] : sweep_region_colours(s.model())) ++count[c];
  EXPECT_EQ(count.size(), 3u);  // source, target, linking
}

}  // namespace
}  // namespace hexpen::render
