#include "core/command.hpp"

#include <gtest/gtest.h>

namespace hexpen::core {
namespace {

TEST(ParseCommand, ReadsCubitsWebcutForms) {
  auto a = std::get<WebcutPlaneCommand>(parse_command("webcut volume 3 with plane xplane offset 50"));
  EXPECT_EQ(a.volumes.ids, std::vector<int>{3});
  EXPECT_EQ(a.plane.normal, (std::array<double, 3>{1, 0, 0}));
  EXPECT_EQ(a.plane.point, (std::array<double, 3>{50, 0, 0}));
  auto b = std::get<WebcutPlaneCommand>(
      parse_command("Webcut Volume all with plane normal 0 1 1 point 1 2 3.5"));
  EXPECT_TRUE(b.volumes.all());
  EXPECT_EQ(b.plane.point, (std::array<double, 3>{1, 2, 3.5}));
  auto c = std::get<WebcutPlaneCommand>(parse_command("webcut volume 1, 4 to 6 with plane zplane"));
  EXPECT_EQ(c.volumes.ids, (std::vector<int>{1, 4, 5, 6}));
}

TEST(ParseCommand, ReadsTheOtherForms) {
  EXPECT_EQ(std::get<ImportCommand>(parse_command("import \"parts/a b.step\"")).path, "parts/a b.step");
  EXPECT_EQ(std::get<ExportCommand>(parse_command("export step 'out.step'")).format, "step");
  EXPECT_TRUE(std::holds_alternative<ImprintCommand>(parse_command("imprint volume all")));
  EXPECT_TRUE(std::holds_alternative<MergeCommand>(parse_command("merge volume all  # glue")));
  EXPECT_TRUE(std::holds_alternative<UndoCommand>(parse_command("undo")));
  EXPECT_TRUE(std::holds_alternative<RedoCommand>(parse_command("redo")));
  auto brick = std::get<BrickCommand>(parse_command("brick x 1 y 2 z 3"));
  EXPECT_EQ(brick.z, 3);
}

TEST(ParseCommand, SaysWhatWasExpected) {
  auto message = [](const char* line) {
    try {
      parse_command(line);
    } catch (const CommandError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("webcut volume 1 with plane xplane offset"), "expected the offset at the end of the line");
  EXPECT_EQ(message("webcut volume with plane xplane"), "expected volume IDs or 'all' at 'with'");
  EXPECT_EQ(message("import parts.step"), "expected the file's path in quotes at 'parts.step'");
  EXPECT_EQ(message("import \"unterminated"), "unterminated quoted string");
  EXPECT_EQ(message("undo twice"), "unexpected 'twice' at 'twice'");
  EXPECT_EQ(message("webcut volume 1 with plane normal 0 0 0 point 0 0 0"), "the plane's normal is zero");
  EXPECT_EQ(message("webcut volume 1 with plane xplane offset nan"), "expected the offset, got 'nan' at 'nan'");
  EXPECT_NE(message("explode"), "accepted");
}

TEST(ParseCommand, KnowsBlankAndCommentLines) {
  EXPECT_TRUE(is_blank_or_comment(""));
  EXPECT_TRUE(is_blank_or_comment("   # note"));
  EXPECT_FALSE(is_blank_or_comment(" undo"));
}

}  // namespace
}  // namespace hexpen::core
