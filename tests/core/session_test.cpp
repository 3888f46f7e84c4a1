#include "core/session.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/cad_io.hpp"
#include "core/pick.hpp"
#include "core/two_hole_block.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::core {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  auto dir = fs::temp_directory_path() / ("hexpen_session_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string read_all(const fs::path& p) { return test::file_text(p); }

TEST(Session, WebcutsABrickIntoTwoVolumesThatShareTheCutFace) {
  Session s;
  s.execute("brick x 10 y 20 z 30");
  auto outcome = s.execute("webcut volume 1 with plane xplane offset 2");
  EXPECT_EQ(outcome.message, "cut volume 1; new volume 2");
  auto volumes = s.model().volumes();
  ASSERT_EQ(volumes.size(), 2u);
  EXPECT_NEAR(volumes[0].volume + volumes[1].volume, 6000, 1e-9 * 6000);
  // One piece is 7 x 20 x 30, the other 3 x 20 x 30.
  EXPECT_NEAR(std::min(volumes[0].volume, volumes[1].volume), 1800, 1e-6);
  auto topo = s.model().topology();
  EXPECT_EQ(topo.shared_surfaces, 1);
  EXPECT_EQ(topo.free_surfaces, 10);
  EXPECT_EQ(s.model().unmerged_overlaps(), 0);
}

TEST(Session, PreviewsACutWithoutDoingIt) {
  Session s;
  s.execute("brick x 10 y 20 z 30");
  const Model preview = s.preview("webcut volume 1 with plane xplane offset 2");
  EXPECT_EQ(preview.volumes().size(), 2u);
  EXPECT_EQ(s.model().volumes().size(), 1u);  // the model, history and undo are as they were
  EXPECT_EQ(s.history().size(), 1u);
  EXPECT_THROW(s.preview("undo"), CommandError);
  EXPECT_THROW(s.preview("webcut volume 9 with plane xplane"), CommandError);
}

TEST(Session, CutsWithAGeneralPlaneAndConservesVolume) {
  Session s;
  s.execute("brick x 10");
  s.execute("webcut volume all with plane normal 1 1 0 point 0 0 0");
  ASSERT_EQ(s.model().volumes().size(), 2u);
  for (const auto& v : s.model().volumes()) EXPECT_NEAR(v.volume, 500, 1e-9 * 500);
}

TEST(Session, KeepsTheIdsOfSurfacesThatTheCutDidNotTouch) {
  Session s;
  s.execute("brick x 10");
  s.execute("webcut volume 1 with plane zplane offset 1");
  s.execute("webcut volume all with plane xplane offset 3");
  // Two cuts of a cube: four volumes; IDs are 1..4 and deterministic.
  EXPECT_EQ(s.model().volume_ids(), (std::vector<int>{1, 2, 3, 4}));
  Session again;
  again.execute("brick x 10");
  again.execute("webcut volume 1 with plane zplane offset 1");
  again.execute("webcut volume all with plane xplane offset 3");
  auto a = s.model().volumes(), b = again.model().volumes();
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_NEAR(a[i].volume, b[i].volume, 1e-9);
  }
}

TEST(Session, ImprintAndMergeShareTheFacesOfTouchingVolumes) {
  Session s;
  s.execute("brick x 10");
  s.execute("webcut volume 1 with plane xplane offset 0");
  s.execute("webcut volume 1 with plane yplane offset 0");  // splits only one half
  EXPECT_GE(s.model().unmerged_overlaps(), 1);  // the half cut alone no longer matches its neighbour
  s.execute("imprint volume all");
  s.execute("merge volume all");
  EXPECT_EQ(s.model().unmerged_overlaps(), 0);
  EXPECT_EQ(s.model().topology().shared_surfaces, 3);  // the y cut, and the x cut split in two
  EXPECT_NEAR(s.model().summary().volume, 1000, 1e-9 * 1000);
}

TEST(Session, UndoAndRedoRestoreTheModel) {
  Session s;
  s.execute("brick x 10");
  s.execute("webcut volume 1 with plane xplane");
  EXPECT_EQ(s.model().volumes().size(), 2u);
  s.execute("undo");
  EXPECT_EQ(s.model().volumes().size(), 1u);
  s.execute("redo");
  EXPECT_EQ(s.model().volumes().size(), 2u);
  s.execute("undo");
  s.execute("undo");
  EXPECT_TRUE(s.model().empty());
  EXPECT_THROW(s.execute("undo"), CommandError);
}

TEST(Session, AFailedCommandChangesNothingAndSaysWhy) {
  Session s;
  s.execute("brick x 10");
  const auto before = s.history();
  for (const char* bad : {"webcut volume 1 with plane xplane offset 50",  // misses
                          "webcut volume 1 with plane xplane offset 5",   // only touches
                          "webcut volume 7 with plane xplane",            // unknown ID
                          "webcut volume 1 with plane wplane", "import \"/no/such.step\"",
                          "frobnicate", "brick x -1", "export step \"/no/dir/x.step\""}) {
    try {
      s.execute(bad, "test.jou:3");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const CommandError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("test.jou:3: '", 0), 0u) << e.what();
    }
    EXPECT_EQ(s.model().volumes().size(), 1u) << bad;
  }
  EXPECT_EQ(s.history(), before);
  try {
    s.execute("webcut volume 7 with plane xplane");
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("volume 7 does not exist"), std::string::npos) << e.what();
  }
}

TEST(Session, JournalsEachCommandAsItCompletes) {
  auto dir = temp_dir();
  auto journal = dir / "session.jou";
  fs::remove(journal);
  {
    Session s(journal.string());
    s.execute("brick x 10");
    EXPECT_EQ(read_all(journal), "brick x 10\n");  // on disk before the next command
    s.execute("webcut volume 1 with plane xplane");
    EXPECT_THROW(s.execute("webcut volume 9 with plane xplane"), CommandError);
    s.execute("undo");
  }
  EXPECT_EQ(read_all(journal), "brick x 10\nwebcut volume 1 with plane xplane\nundo\n");
  // Replaying the journal gives the same model.
  Session replay;
  run_journal(replay, journal.string());
  EXPECT_EQ(replay.model().volumes().size(), 1u);
  fs::remove_all(dir);
}

TEST(Session, RunsAJournalOnTheTwoHoleBlockAndExportsIt) {
  auto dir = temp_dir();
  export_step(make_two_hole_block(), (dir / "block.step").string());
  std::ofstream(dir / "cut.jou") << "# cut between the holes\n"
                                    "import \"block.step\"\n"
                                    "\n"
                                    "webcut volume 1 with plane xplane offset 50\n"
                                    "imprint volume all\n"
                                    "merge volume all\n"
                                    "export step \"cut.step\"\n";
  Session s("", dir.string());
  auto outcomes = run_journal(s, (dir / "cut.jou").string());
  EXPECT_EQ(outcomes.size(), 5u);
  const double pi = std::numbers::pi;
  EXPECT_NEAR(s.model().summary().volume, 240000 - 10000 * pi, 1e-6 * 240000);
  EXPECT_EQ(s.model().topology().shared_surfaces, 1);
  // The exported file holds both volumes with their shared face.
  Session reread;
  reread.execute("import \"" + (dir / "cut.step").string() + "\"");
  EXPECT_EQ(reread.model().volumes().size(), 2u);
  fs::remove_all(dir);
}

TEST(Session, AJournalNumbersTheSurfacesTheSameWayEveryTime) {
  // Cuts through one volume at a time, then imprint and merge: the faces glued by the merge and
  // the pieces of the split ones take their IDs by rule (the lowest of those they came from),
  // not by where OpenCASCADE's shapes lie in memory, so a journal's surface 15 is the same
  // surface in every run and meshes the same way.
  auto dir = temp_dir();
  export_step(make_two_hole_block(), (dir / "block.step").string());
  std::ofstream(dir / "cut.jou") << "import \"block.step\"\n"
                                    "webcut volume 1 with plane xplane offset 50\n"
                                    "webcut volume 2 with plane yplane offset 25.9\n"
                                    "webcut volume 3 with plane yplane offset 44.3\n"
                                    "webcut volume 2 with plane zplane offset 14.9\n"
                                    "webcut volume 3 with plane zplane offset 24.6\n"
                                    "imprint volume all\n"
                                    "merge volume all\n";
  auto surfaces = [&] {
    Session s("", dir.string());
    run_journal(s, (dir / "cut.jou").string());
    std::vector<std::vector<int>> of_volume;
    for (int id : s.model().volume_ids()) of_volume.push_back(surfaces_of_volume(s.model(), id));
    return of_volume;
  };
  const auto first = surfaces();
  ASSERT_EQ(first.size(), 6u);
  for (int run = 0; run < 4; ++run) EXPECT_EQ(surfaces(), first) << "run " << run + 2;
  fs::remove_all(dir);
}

TEST(Session, NamesTheJournalLineOfTheFailingCommand) {
  auto dir = temp_dir();
  std::ofstream(dir / "bad.jou") << "brick x 10\n# fine so far\nwebcut volume 1 with plane xplane offset 99\n";
  Session s;
  try {
    run_journal(s, (dir / "bad.jou").string());
    FAIL();
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jou:3: 'webcut"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.model().volumes().size(), 1u);  // the commands before it stay done
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hexpen::core
