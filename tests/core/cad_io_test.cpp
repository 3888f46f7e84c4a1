#include "core/cad_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/two_hole_block.hpp"

namespace hexpen::core {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("hexpen_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(CadIo, RoundTripsTheTwoHoleBlock) {
  Model model = make_two_hole_block();
  const auto path = temp_path("block.step");
  export_step(model, path);
  auto before = model.summary();
  auto after = import_cad(path).summary();
  EXPECT_EQ(after.volumes, before.volumes);
  EXPECT_EQ(after.surfaces, before.surfaces);
  EXPECT_EQ(after.curves, before.curves);
  EXPECT_NEAR(after.volume, before.volume, 1e-6 * before.volume);
  std::filesystem::remove(path);
}

TEST(CadIo, NamesTheFileItCannotRead) {
  try {
    import_cad("/nonexistent/part.step");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/part.step"), std::string::npos);
  }
  const auto junk = temp_path("junk.step");
  std::ofstream(junk) << "ISO-10303-21;\nthis is not STEP\n";
  EXPECT_THROW(import_cad(junk), ModelError);
  std::filesystem::remove(junk);
}

TEST(CadIo, RefusesToWriteAnEmptyModel) {
  EXPECT_THROW(export_step(Model(), temp_path("empty.step")), ModelError);
}

}  // namespace
}  // namespace hexpen::core
