// bench/msh_check, the independent reader of hexpen's meshes (Gmsh alone), against a mesh
// hexpen wrote and against a file with every fault it looks for.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/run_hexpen.hpp"

namespace hexpen::test {
namespace {

nlohmann::json check(const std::string& msh) {
  const auto r = run_program(HEXPEN_MSH_CHECK, "'" + msh + "'");
  EXPECT_EQ(r.exit_code, 0) << msh;
  return nlohmann::json::parse(r.out);
}

TEST(MshCheck, FindsWhatHexpenReportsInTheDemosMesh) {
  const auto dir = std::filesystem::temp_directory_path() / "hexpen_msh_check";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(run_hexpen("demo --no-picture --out '" + dir.string() + "'").exit_code, 0);
  std::filesystem::copy(std::string(HEXPEN_SOURCE_DIR) + "/data/demo/cut_between_holes.jou", dir / "cut.jou");
  const auto msh = (dir / "m.msh").string();
  const auto r = run_hexpen("mesh --json --journal '" + (dir / "cut.jou").string() + "' --size 5 --out '" + msh + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto ours = nlohmann::json::parse(r.out);
  const auto theirs = check(msh);
  EXPECT_EQ(theirs["hexes"], ours["hexes"]);
  EXPECT_EQ(theirs["nodes"], ours["nodes"]);
  EXPECT_NEAR(theirs["sj_min"].get<double>(), ours["sj_min"].get<double>(), 1e-5);
  EXPECT_NEAR(theirs["sj_mean"].get<double>(), ours["sj_mean"].get<double>(), 1e-5);
  EXPECT_EQ(theirs["coincident_nodes"], 0);  // the halves' interface is merged
  EXPECT_EQ(theirs["faces_used_more_than_twice"], 0);
  EXPECT_EQ(theirs["boundary_edges_not_on_two"], 0);  // the boundary closes up
  EXPECT_EQ(theirs["inverted"], 0);
  std::filesystem::remove_all(dir);
}

// Two unit cubes stacked, a third on the first turned inside out (its faces are the first's, so
// their common face is used three times), and a thirteenth node on the first.
TEST(MshCheck, CountsCoincidentNodesOverusedFacesOpenEdgesAndInvertedHexes) {
  const auto c = check(std::string(HEXPEN_SOURCE_DIR) + "/tests/app/fixtures/three_hexes_one_overlapping.msh");
  EXPECT_EQ(c["hexes"], 3);
  EXPECT_EQ(c["coincident_nodes"], 1);
  EXPECT_EQ(c["faces_used_more_than_twice"], 1);
  // Only the upper cube's five outer faces are boundary faces (the lower cube's are used twice),
  // so the four edges round its bottom are each on one.
  EXPECT_EQ(c["boundary_edges_not_on_two"], 4);
  EXPECT_EQ(c["inverted"], 1);
  EXPECT_DOUBLE_EQ(c["sj_min"].get<double>(), -1);
}

TEST(MshCheck, CountsAHexWithAnEdgeUnderAHundredthOfItsLongestAsThin) {
  // A box 1 x 1 x 0.005: a perfect scaled Jacobian, and an edge 0.005 of its longest.
  const auto thin = std::filesystem::temp_directory_path() / "hexpen_msh_check_thin.msh";
  std::ofstream(thin) << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 8 1 8\n3 1 0 8\n1\n2\n3\n4\n5\n6\n7\n8\n"
                         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 0.005\n1 0 0.005\n1 1 0.005\n0 1 0.005\n$EndNodes\n"
                         "$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 7 8\n$EndElements\n";
  const auto c = check(thin.string());
  EXPECT_DOUBLE_EQ(c["sj_min"].get<double>(), 1);
  EXPECT_NEAR(c["edge_ratio_min"].get<double>(), 0.005, 1e-6);
  EXPECT_EQ(c["thin_hexes"], 1);
  // The unit cubes of the file with every fault are not thin.
  const auto cubes = check(std::string(HEXPEN_SOURCE_DIR) + "/tests/app/fixtures/three_hexes_one_overlapping.msh");
  EXPECT_EQ(cubes["thin_hexes"], 0);
  EXPECT_DOUBLE_EQ(cubes["edge_ratio_min"].get<double>(), 1);
  std::filesystem::remove(thin);
}

TEST(MshCheck, AFileGmshCannotReadFailsAndSaysSo) {
  const auto bad = std::filesystem::temp_directory_path() / "hexpen_msh_check_bad.msh";
  std::ofstream(bad) << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2\n";
  const auto r = run_program(HEXPEN_MSH_CHECK, "'" + bad.string() + "'", true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("hexpen_msh_check_bad.msh"), std::string::npos) << r.out;
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace hexpen::test
