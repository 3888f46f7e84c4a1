#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/app/run_hexpen.hpp"

namespace hexpen::test {
namespace {

TEST(Cli, PrintsItsVersion) {
  auto r = run_hexpen("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("hexpen ", 0), 0u) << r.out;
}

TEST(Cli, HelpListsTheDemoAndEachSubcommandHasHelp) {
  auto r = run_hexpen("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("demo"), std::string::npos);
  auto d = run_hexpen("demo --help");
  EXPECT_EQ(d.exit_code, 0);
  EXPECT_NE(d.out.find("--out"), std::string::npos);
}

TEST(Cli, AMistakeOfTheUsersExitsWithOneAndOneLine) {
  auto r = run_hexpen("frobnicate", true);
  EXPECT_EQ(r.exit_code, 1);
  auto bad_dir = run_hexpen("demo --no-picture --out /proc/hexpen-cannot-be-here", true);
  EXPECT_EQ(bad_dir.exit_code, 1);
  EXPECT_NE(bad_dir.out.find("/proc/hexpen-cannot-be-here"), std::string::npos) << bad_dir.out;
  EXPECT_EQ(std::count(bad_dir.out.begin(), bad_dir.out.end(), '\n'), 1) << bad_dir.out;
}

TEST(Cli, DemoWritesTheBlockAsStepAndPrintsItsSummary) {
  auto dir = std::filesystem::temp_directory_path() / "hexpen_cli_demo";
  std::filesystem::remove_all(dir);
  auto r = run_hexpen("demo --no-picture --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["summary"]["volumes"], 1);
  EXPECT_EQ(j["summary"]["surfaces"], 8);
  EXPECT_EQ(j["step_reread"]["surfaces"], 8);
  EXPECT_NEAR(j["step_reread"]["volume"].get<double>(), j["summary"]["volume"].get<double>(), 1e-3);
  EXPECT_TRUE(std::filesystem::exists(dir / "two_hole_block.step"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexpen::test
