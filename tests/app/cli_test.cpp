#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/run_hexpen.hpp"
#include "tests/shared_data.hpp"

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
  // The bundled pen capture: a line between the holes, then alpha (cut), triangle (imprint and
  // merge), rectangle (mesh), into two halves that share the cut face.
  ASSERT_EQ(j["strokes"].size(), 4u);
  EXPECT_EQ(j["strokes"][0]["role"], "geometry");
  EXPECT_EQ(j["strokes"][1]["action"], "webcut");
  EXPECT_EQ(j["strokes"][2]["action"], "imprint-merge");
  EXPECT_EQ(j["strokes"][3]["action"], "mesh");
  ASSERT_EQ(j["volumes"].size(), 2u);
  EXPECT_EQ(j["shared_surfaces"], 1);
  EXPECT_NEAR(j["decomposed"]["volume"].get<double>(), j["summary"]["volume"].get<double>(), 1e-3);
  EXPECT_TRUE(std::filesystem::exists(dir / "two_hole_block_decomposed.step"));
  EXPECT_TRUE(std::filesystem::exists(dir / "session.jou"));
  EXPECT_EQ(test::file_text(dir / "session.jou").find("webcut volume 1 with sheet swept from polyline"),
            test::file_text(dir / "session.jou").find('\n') + 1);
  EXPECT_GT(j["mesh"]["hexes"].get<int>(), 1000);
  EXPECT_GT(j["mesh"]["sj_min"].get<double>(), 0.5);
  EXPECT_EQ(j["mesh"]["nonconformal_surfaces"], 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "two_hole_block.msh"));
  EXPECT_EQ(j["typed_journal"]["volumes"], 2);  // the same cut typed
  EXPECT_TRUE(j["png"].empty());                 // --no-picture
  std::filesystem::remove_all(dir);
}

TEST(Cli, DemoDrawsThePicturesBeforeAndAfterTheCut) {
  auto dir = std::filesystem::temp_directory_path() / "hexpen_cli_demo_pictures";
  std::filesystem::remove_all(dir);
  auto r = run_hexpen("demo --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  if (j.contains("png_skipped")) GTEST_SKIP() << "no display: " << j["png_skipped"];
  ASSERT_EQ(j["png"].size(), 3u);
  for (const char* name : {"before.png", "after.png", "mesh.png"})
    EXPECT_GT(std::filesystem::file_size(dir / name), 5000u) << name;
  std::filesystem::remove_all(dir);
}

TEST(Cli, RunExecutesAJournalAndPrintsJson) {
  auto dir = std::filesystem::temp_directory_path() / "hexpen_cli_run";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "cut.jou") << "brick x 10\nwebcut volume 1 with plane zplane offset 2\n";
  auto r = run_hexpen("run --json '" + (dir / "cut.jou").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["volumes"].size(), 2u);
  EXPECT_EQ(j["volumes"][0]["id"], 1);
  EXPECT_EQ(j["volumes"][0]["faces"], 6);
  EXPECT_NEAR(j["total_volume"].get<double>(), 1000, 1e-6);
  EXPECT_EQ(j["shared_faces"], 1);
  EXPECT_EQ(j["free_faces"], 10);
  std::filesystem::remove_all(dir);
}

TEST(Cli, RunNamesTheJournalLineAtFaultAndExitsWithOne) {
  auto dir = std::filesystem::temp_directory_path() / "hexpen_cli_run_bad";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.jou") << "brick x 10\nwebcut volume 4 with plane xplane\n";
  auto r = run_hexpen("run '" + (dir / "bad.jou").string() + "'", true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("bad.jou:2: 'webcut volume 4 with plane xplane': volume 4 does not exist"),
            std::string::npos)
      << r.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, ReplaySummarisesARecordingAsJson) {
  auto r = run_hexpen("replay '" + std::string(HEXPEN_SOURCE_DIR) + "/tests/input/fixtures/pen_two_strokes.evemu'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "evemu");
  ASSERT_EQ(j["devices"].size(), 1u);
  const auto& d = j["devices"][0];
  EXPECT_EQ(d["vid_pid"], "056a:0315");
  EXPECT_EQ(d["events"], 30);
  EXPECT_EQ(d["proximity_in"], 1);
  EXPECT_EQ(d["strokes"], 2);
  EXPECT_EQ(d["pressure_frames"], 3);
  EXPECT_EQ(d["max_pressure_raw"], 8191);
  EXPECT_EQ(d["tools"], nlohmann::json::array({"pen"}));
  EXPECT_EQ(d["tilt"], true);
  EXPECT_TRUE(j.contains("seconds"));
}

TEST(Cli, ReplayWritesSamplesAndStrokes) {
  auto dir = std::filesystem::temp_directory_path() / "hexpen_cli_replay";
  std::filesystem::create_directories(dir);
  auto r = run_hexpen("replay '" + std::string(HEXPEN_SOURCE_DIR) + "/tests/input/fixtures/pen_two_strokes.evemu' --samples '" +
                      (dir / "s.tsv").string() + "' --strokes '" + (dir / "k.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream samples(dir / "s.tsv");
  int lines = 0;
  for (std::string line; std::getline(samples, line);) ++lines;
  EXPECT_EQ(lines, 1 + 7);  // header and the 7 samples
  std::ifstream strokes_file(dir / "k.json");
  auto strokes = nlohmann::json::parse(strokes_file);
  ASSERT_EQ(strokes["strokes"].size(), 2u);
  EXPECT_EQ(strokes["strokes"][0]["points"].size(), 2u);
  EXPECT_EQ(strokes["strokes"][0]["tool"], "pen");
  std::filesystem::remove_all(dir);
}

TEST(Cli, ReplayOfAMalformedRecordingNamesTheLine) {
  auto path = std::filesystem::temp_directory_path() / "hexpen_bad.evemu";
  std::ofstream(path) << "# EVEMU 1.3\nN: pen\nE: 0.000000 0003 0000 10\nE: 0.1 0003\n";
  auto r = run_hexpen("replay '" + path.string() + "'", true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("hexpen_bad.evemu:4:"), std::string::npos) << r.out;
  std::filesystem::remove(path);
}

TEST(Cli, DevicesListsTabletsOrSaysThereAreNone) {
  auto r = run_hexpen("devices");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.out.find("no tablets found") != std::string::npos ||
              r.out.find("evdev ") != std::string::npos || r.out.find("hidraw ") != std::string::npos)
      << r.out;
}

TEST(Cli, RecordNamesTheDeviceItCannotOpen) {
  auto r = run_hexpen("record --device /dev/input/hexpen-none --out /tmp/hexpen-none.evemu", true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("/dev/input/hexpen-none"), std::string::npos) << r.out;
}

TEST(Cli, GesturesEvalPrintsTheAccuracy) {
  auto path = std::filesystem::temp_directory_path() / "hexpen_gestures.tsv";
  std::ofstream(path) << "v\t1\tfast\t0\t0,0,0 5,10,1 10,0,2\n"
                         "caret\t1\tfast\t0\t0,10,0 5,0,1 10,10,2\n"
                         "v\t1\tfast\t1\t0,1,0 5,11,1 11,0,2\n"
                         "caret\t1\tfast\t1\t0,9,0 5,0,1 10,11,2\n";
  auto r = run_hexpen("gestures eval --json '" + path.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["samples"], 2);
  EXPECT_DOUBLE_EQ(j["accuracy"].get<double>(), 1.0);
  for (const char* key : {"per_class", "confusions", "us_mean", "us_p95"}) EXPECT_TRUE(j.contains(key)) << key;
  r = run_hexpen("gestures eval --json --protocol user-independent '" + path.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(run_hexpen("gestures eval --templates-per-class 0 '" + path.string() + "'").exit_code, 1);
  std::filesystem::remove(path);
}

TEST(Cli, GesturesRecogniseTurnsTheProjectsGestureSessionIntoActions) {
  const std::string capture = std::string(HEXPEN_SOURCE_DIR) + "/tests/gestures/fixtures/gesture_session.evemu";
  auto r = run_hexpen("gestures recognise --json --templates /nonexistent/none.tsv '" + capture + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  std::vector<std::string> actions;
  for (const auto& g : j["gestures"]) actions.push_back(g["action"]);
  EXPECT_EQ(actions, (std::vector<std::string>{"webcut", "sweep", "extend", "offset", "trim", "toggle-snapping",
                                               "accept", "cancel", "undo", "redo", "imprint-merge", "mesh", ""}));
}

TEST(Cli, GesturesAddAppendsTheCapturesStrokesAsATemplate) {
  const auto dir = std::filesystem::temp_directory_path() / "hexpen_cli_gestures_add";
  std::filesystem::remove_all(dir);
  const auto templates = dir / "own.tsv";
  const std::string capture = std::string(HEXPEN_SOURCE_DIR) + "/tests/input/fixtures/pen_two_strokes.evemu";
  auto r = run_hexpen("gestures add hook '" + capture + "' --templates '" + templates.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("added hook (2 strokes"), std::string::npos) << r.out;
  r = run_hexpen("gestures add hook '" + capture + "' --templates '" + templates.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // The file is a dataset like any other: the user can measure their own templates.
  r = run_hexpen("gestures eval --json '" + templates.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["samples"], 1);
  // A bad name or a capture without strokes changes nothing.
  const auto before = std::filesystem::file_size(templates);
  EXPECT_EQ(run_hexpen("gestures add 'two words' '" + capture + "' --templates '" + templates.string() + "'", true).exit_code, 1);
  EXPECT_EQ(run_hexpen("gestures add hook /nonexistent.evemu --templates '" + templates.string() + "'", true).exit_code, 1);
  EXPECT_EQ(std::filesystem::file_size(templates), before);
  std::filesystem::remove_all(dir);
}

TEST(Cli, GesturesRecogniseNamesTheLineOfABadBindingsFile) {
  const auto bindings = std::filesystem::temp_directory_path() / "hexpen_bad_bindings.conf";
  std::ofstream(bindings) << "alpha 30 webcut always\nline 30 explode button\n";
  const std::string capture = std::string(HEXPEN_SOURCE_DIR) + "/tests/gestures/fixtures/gesture_session.evemu";
  auto r = run_hexpen("gestures recognise --bindings '" + bindings.string() + "' '" + capture + "'", true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(bindings.string() + ":2: unknown action 'explode'"), std::string::npos) << r.out;
  std::filesystem::remove(bindings);
}

TEST(Cli, MeshSweepsTheDemoJournalIntoAConformalAllHexMesh) {
  const auto dir = std::filesystem::temp_directory_path() / "hexpen_cli_mesh";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(run_hexpen("demo --no-picture --out '" + dir.string() + "'").exit_code, 0);
  const auto out = (dir / "m.vtu").string();
  // The journal imports two_hole_block.step from its own folder: run it beside the demo's STEP.
  std::filesystem::copy(std::string(HEXPEN_SOURCE_DIR) + "/data/demo/cut_between_holes.jou", dir / "cut.jou");
  auto r = run_hexpen("mesh --json --journal '" + (dir / "cut.jou").string() + "' --size 5 --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"hexes", "nodes", "volumes", "sj_min", "sj_mean", "sj_below_0_2", "sj_below_0_5", "seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  // And what the scaled Jacobian does not see: the least edge ratio, and no hex under 0.01.
  EXPECT_GT(j["edge_ratio_min"].get<double>(), 0.01);
  EXPECT_EQ(j["thin_hexes"], 0);
  EXPECT_EQ(j["volumes"].size(), 2u);
  int binned = 0;
  for (const auto& v : j["volumes"]) {
    EXPECT_EQ(v["scheme"], "sweep");
    EXPECT_GT(v["sj_min"].get<double>(), 0.5);
    // Each volume's histogram counts its own hexes, in 20 bins; together, the whole mesh's.
    ASSERT_EQ(v["sj_histogram"].size(), 20u);
    int count = 0;
    for (int n : v["sj_histogram"]) count += n;
    EXPECT_EQ(count, v["hexes"].get<int>());
    binned += count;
  }
  EXPECT_EQ(binned, j["hexes"].get<int>());
  // Where the worst hex is: in one of the volumes, inside the 100 x 60 x 40 block, and the worst
  // of that volume's.
  ASSERT_EQ(j["sj_min_at"].size(), 3u);
  EXPECT_GE(j["sj_min_at"][0].get<double>(), 0);
  EXPECT_LE(j["sj_min_at"][0].get<double>(), 100);
  bool found = false;
  for (const auto& v : j["volumes"]) {
    if (v["id"] != j["sj_min_volume"]) continue;
    found = true;
    EXPECT_EQ(v["sj_min_at"], j["sj_min_at"]);
    EXPECT_EQ(v["sj_min"], j["sj_min"]);
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(j["nonconformal_surfaces"], 0);
  EXPECT_TRUE(j["nonconformal_surface_ids"].empty());  // which surfaces, when some are
  EXPECT_TRUE(std::filesystem::exists(out));
  // The uncut block cannot be swept: exit 1, and the reason names a surface.
  r = run_hexpen("mesh '" + (dir / "two_hole_block.step").string() + "' --out '" + (dir / "none.msh").string() + "'", true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("cannot be swept"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "none.msh"));
  EXPECT_EQ(run_hexpen("mesh --out x.msh", true).exit_code, 1);
  std::filesystem::remove_all(dir);
}

TEST(Cli, SessionReplaysTheProjectsPenCaptureToAMergedMeshedBlock) {
  const auto dir = std::filesystem::temp_directory_path() / "hexpen_cli_session";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(run_hexpen("demo --no-picture --out '" + dir.string() + "'").exit_code, 0);
  const std::string capture = std::string(HEXPEN_SOURCE_DIR) + "/data/demo/two_hole_block_session.evemu";
  auto r = run_hexpen("session '" + (dir / "two_hole_block.step").string() + "' --replay '" + capture +
                      "' --view top --json --journal-out '" + (dir / "pen.jou").string() + "' --mesh-out '" +
                      (dir / "pen.msh").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["journal"].size(), 4u);
  EXPECT_EQ(j["journal"][1].get<std::string>().rfind("webcut volume 1 with sheet swept from polyline", 0), 0u);
  EXPECT_EQ(j["journal"][3], "merge volume all");
  EXPECT_EQ(j["volumes"], 2);
  EXPECT_EQ(j["shared_faces"], 1);
  EXPECT_GT(j["mesh"]["sj_min"].get<double>(), 0.5);
  EXPECT_EQ(j["mesh"]["nonconformal_surfaces"], 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "pen.msh"));
  // The journal it wrote replays to the same model.
  r = run_hexpen("run --json '" + (dir / "pen.jou").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["volumes"].size(), 2u);
  EXPECT_EQ(run_hexpen("session '" + (dir / "two_hole_block.step").string() + "' --replay /nonexistent.evemu", true).exit_code, 1);
  std::filesystem::remove_all(dir);
}

TEST(Cli, AnalyzeWritesTheMedialObjectsCounts) {
  const auto dir = std::filesystem::temp_directory_path() / "hexpen_cli_analyze";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "brick.jou") << "brick x 4 y 3 z 1\nexport brep \"brick.brep\"\n";
  ASSERT_EQ(run_hexpen("run '" + (dir / "brick.jou").string() + "'").exit_code, 0);
  auto r = run_hexpen("analyze '" + (dir / "brick.brep").string() + "' --json '" + (dir / "mo.json").string() +
                      "' --mo '" + (dir / "mo.vtp").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(test::file_text(dir / "mo.json"));
  // A brick's one centre sheet is one region: nothing to cut, no junction between regions.
  EXPECT_EQ(j["groups"]["non_manifold"], 0);
  EXPECT_EQ(j["junctions"]["M"], 0);
  EXPECT_EQ(j["junctions"]["N"], 0);
  EXPECT_TRUE(j["cut_suggestions"].is_array() && j["cut_suggestions"].empty());
  EXPECT_TRUE(j["mo"]["degenerate"].is_array());
  const std::string vtp = test::file_text(dir / "mo.vtp");
  EXPECT_NE(vtp.find("<VTKFile type=\"PolyData\""), std::string::npos);
  EXPECT_EQ(vtp.find("NumberOfPolys=\"0\""), std::string::npos);  // the sheets are there
  EXPECT_EQ(j["mo"]["sheets"], 13);
  EXPECT_EQ(j["mo"]["flaps"], 12);
  EXPECT_EQ(j["mo"]["trimmed_sheets"], 1);
  EXPECT_EQ(j["mo"]["curves_by_valence"]["3"], 12);
  EXPECT_EQ(j["mo"]["vertices"], 4);
  for (const char* key : {"sampling", "medial", "grouping", "total"}) EXPECT_TRUE(j["seconds"].contains(key)) << key;
  EXPECT_EQ(j["groups"]["two_manifold"], 1);
  ASSERT_EQ(j["groups"]["list"].size(), 1u);
  for (const char* key : {"id", "kind", "source_faces", "target_faces", "sweep_direction"})
    EXPECT_TRUE(j["groups"]["list"][0].contains(key)) << key;
  EXPECT_EQ(run_hexpen("analyze /nonexistent.step", true).exit_code, 1);
  // Every run gives the same answer, in the same order (not the order of the addresses that
  // the Delaunay cells happen to get in this process), timings apart.
  auto answer = [&] {
    EXPECT_EQ(run_hexpen("analyze '" + (dir / "brick.brep").string() + "' --json '" + (dir / "again.json").string() + "'").exit_code, 0);
    auto again = nlohmann::json::parse(test::file_text(dir / "again.json"));
    again.erase("seconds");
    return again.dump();
  };
  const std::string first = answer();
  for (int run = 0; run < 3; ++run) EXPECT_EQ(answer(), first);
  std::filesystem::remove_all(dir);
}

TEST(Cli, SnapshotWritesAPngOfTheSweepRegions) {
  const auto dir = std::filesystem::temp_directory_path() / "hexpen_cli_snapshot";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(run_hexpen("demo --no-picture --out '" + dir.string() + "'").exit_code, 0);
  const auto png = dir / "regions.png";
  auto r = run_hexpen("snapshot '" + (dir / "two_hole_block_decomposed.step").string() + "' --regions --size 320x240 --out '" +
                      png.string() + "'", true);
  if (r.out.find("cannot start GLFW") != std::string::npos) GTEST_SKIP() << "no display: " << r.out;
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  EXPECT_EQ(run_hexpen("snapshot x.step --size 3x3 --out y.png", true).exit_code, 1);
  std::filesystem::remove_all(dir);
}

TEST(Cli, StrokesClassifyPrintsARowPerSampleAndASummary) {
  auto path = std::filesystem::temp_directory_path() / "hexpen_strokes.tsv";
  std::ofstream(path) << "# class\tsubject\tcondition\tindex\tstrokes\n"
                         "line\t1\tfast\t0\t0,0,0 10,0,10 20,0,20 30,0,30 40,0,40 50,0,50\n"
                         "x\t1\tfast\t1\t0,0,0 10,10,10 20,20,20 | 20,0,30 10,10,40 0,20,50\n";
  auto r = run_hexpen("strokes classify '" + path.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("0\tline\tline\t"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1\tx\tline+line\t"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("# 2 samples: line 3"), std::string::npos) << r.out;
  // Counted against the bundled expectations: a line should be a line, an x a polyline.
  EXPECT_NE(r.out.find("# as expected: 1 of 2 samples (50.00 %) in 2 classes"), std::string::npos) << r.out;
  auto json = nlohmann::json::parse(run_hexpen("strokes classify '" + path.string() + "' --json").out);
  EXPECT_EQ(json["expected"]["per_class"]["line"]["correct"], 1);
  EXPECT_EQ(json["expected"]["per_class"]["x"]["correct"], 0);
  auto bad = run_hexpen("strokes classify /nonexistent.tsv", true);
  EXPECT_EQ(bad.exit_code, 1);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hexpen::test
