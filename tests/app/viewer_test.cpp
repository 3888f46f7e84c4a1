// `hexpen view` for real, under the X display scripts/test gives (xvfb-run, Mesa llvmpipe): a
// capture replayed at its pace does what `hexpen session` does headless, and real mouse input
// (sent through the X server by xdotool) draws, cuts, imprints, merges and meshes.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/two_hole_block.hpp"
#include "pen/camera.hpp"
#include "render/image.hpp"
#include "tests/app/run_hexpen.hpp"
#include "tests/shared_data.hpp"

extern char** environ;

namespace hexpen::test {
namespace {

namespace fs = std::filesystem;

const std::string kCapture = std::string(HEXPEN_SOURCE_DIR) + "/data/demo/two_hole_block_session.evemu";

bool has_display() { return std::getenv("DISPLAY") != nullptr; }

// The demo's model in a fresh folder.
fs::path demo_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  EXPECT_EQ(run_hexpen("demo --no-picture --out '" + dir.string() + "'").exit_code, 0);
  return dir;
}

int count_pixels(const render::Image& img, bool (*like)(const std::uint8_t*)) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += like(img.pixel(x, y));
  return n;
}

bool greenish(const std::uint8_t* p) { return p[1] > 150 && p[1] > p[0] + 60 && p[1] > p[2] + 60; }

TEST(Viewer, ReplaysTheBundledCaptureAsTheHeadlessSessionDoes) {
  if (!has_display()) GTEST_SKIP() << "no X display (scripts/test runs the tests under xvfb-run)";
  const auto dir = demo_dir("hexpen_viewer_replay");
  const std::string model = (dir / "two_hole_block.step").string();
  auto view = run_hexpen("view '" + model + "' --replay '" + kCapture + "' --view top --exit-after-replay --json" +
                         " --journal-out '" + (dir / "view.jou").string() + "' --screenshot '" +
                         (dir / "view.png").string() + "'", true);
  ASSERT_EQ(view.exit_code, 0) << view.out;
  const auto v = nlohmann::json::parse(view.out.substr(view.out.find('{')));
  auto session = run_hexpen("session '" + model + "' --replay '" + kCapture + "' --view top --json");
  ASSERT_EQ(session.exit_code, 0) << session.out;
  const auto s = nlohmann::json::parse(session.out);
  EXPECT_EQ(v["journal"], s["journal"]);  // the same pipeline, live or headless
  ASSERT_EQ(v["strokes"].size(), 4u);
  EXPECT_EQ(v["strokes"][3]["action"], "mesh");
  EXPECT_EQ(file_text(dir / "view.jou").find("merge volume all") != std::string::npos, true);
  // Every inked sample was drawn in the frame after it arrived.
  EXPECT_GT(v["ink_samples"].get<int>(), 300);
  EXPECT_EQ(v["ink_frames_late"], 0);
  // The last frame shows the mesh (green: good quality) and the HUD (not blank).
  const auto png = render::read_png((dir / "view.png").string());
  EXPECT_EQ(png.width, 1200);
  EXPECT_GT(count_pixels(png, greenish), 50000);
  fs::remove_all(dir);
}

// Runs a command in the background; returns its pid.
pid_t spawn(const std::string& command) {
  pid_t pid = 0;
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  EXPECT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  return pid;
}

std::string moves_along(const std::vector<std::pair<int, int>>& corners, int steps) {
  std::string out;
  for (std::size_t c = 1; c < corners.size(); ++c)
    for (int i = 0; i <= steps; ++i) {
      const int x = corners[c - 1].first + (corners[c].first - corners[c - 1].first) * i / steps;
      const int y = corners[c - 1].second + (corners[c].second - corners[c - 1].second) * i / steps;
      out += " mousemove --window $W " + std::to_string(x) + " " + std::to_string(y);
    }
  return out;
}

TEST(Viewer, TheMouseDrawsCutsAndMeshes) {
  if (!has_display()) GTEST_SKIP() << "no X display (scripts/test runs the tests under xvfb-run)";
  if (std::system("command -v xdotool >/dev/null") != 0) GTEST_SKIP() << "xdotool is not installed (scripts/packages.txt)";
  const auto dir = demo_dir("hexpen_viewer_mouse");
  const std::string journal = (dir / "mouse.jou").string(), json = (dir / "mouse.json").string();
  const pid_t viewer = spawn("'" + std::string(HEXPEN_BINARY) + "' view '" + (dir / "two_hole_block.step").string() +
                             "' --view top --size 800x600 --seconds 60 --json --journal-out '" + journal + "' > '" + json +
                             "' 2>&1");
  // Where the top face's line x = 50 crosses the window, from past one side to past the other.
  const auto cam = pen::framed_view("top", {0, 0, 0}, {100, 60, 40}, 800.0 / 600);
  const auto a = cam.project({50, 70, 40}, 800, 600), b = cam.project({50, -10, 40}, 800, 600);
  const auto top = cam.project({75, 45, 40}, 800, 600);  // on the top face, right of the cut
  const std::string find = "W=$(xdotool search --sync --onlyvisible --name '^hexpen$' | head -1)\n";
  const std::string line = moves_along({{int(a.x()), int(a.y())}, {int(b.x()), int(b.y())}}, 60);
  const std::string triangle = moves_along({{600, 330}, {690, 500}, {510, 500}, {600, 330}}, 15);
  const std::string rectangle = moves_along({{520, 300}, {720, 300}, {720, 450}, {520, 450}, {520, 300}}, 15);
  const std::string script =
      find + "sleep 1\n" +
      "xdotool mousemove --window $W " + std::to_string(int(a.x())) + " " + std::to_string(int(a.y())) +
      " mousedown 1" + line + " mouseup 1\nsleep 2\n" +       // a stroke between the holes (left button)
      "xdotool windowfocus $W key Return\nsleep 2\n" +        // Enter: cut with it
      "xdotool mousemove --window $W " + std::to_string(int(top.x())) + " " + std::to_string(int(top.y())) +
      " keydown ctrl click 1 keyup ctrl\nsleep 1\n" +         // Ctrl + click picks the top face
      // The right button draws gestures: a triangle (imprint and merge), a rectangle (mesh).
      "xdotool mousemove --window $W 600 330 mousedown 3" + triangle + " mouseup 3\nsleep 2\n" +
      "xdotool mousemove --window $W 520 300 mousedown 3" + rectangle + " mouseup 3\nsleep 5\n" +
      "xdotool key q\n";
  std::ofstream(dir / "mouse.sh") << script;
  EXPECT_EQ(std::system(("timeout 40 sh '" + (dir / "mouse.sh").string() + "'").c_str()), 0) << script;
  int status = 0;
  waitpid(viewer, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << file_text(json);
  const auto text = file_text(json);
  const auto j = nlohmann::json::parse(text.substr(text.find('{')));
  ASSERT_EQ(j["strokes"].size(), 4u) << text;
  EXPECT_EQ(j["strokes"][0]["primitive"], "line");
  EXPECT_EQ(j["strokes"][1]["action"], "accept");
  EXPECT_EQ(j["strokes"][2]["action"], "imprint-merge");
  EXPECT_EQ(j["strokes"][3]["action"], "mesh");
  EXPECT_EQ(j["volumes"], 2);
  ASSERT_EQ(j["picks"].size(), 1u);
  EXPECT_EQ(j["picks"][0].get<std::string>().rfind("surface ", 0), 0u) << j["picks"];
  const auto jou = file_text(journal);
  EXPECT_NE(jou.find("webcut volume 1 with sheet swept from polyline"), std::string::npos) << jou;
  EXPECT_NE(jou.find("merge volume all"), std::string::npos) << jou;
  fs::remove_all(dir);
}

TEST(Viewer, ShowsTheMedialObjectInsideTheModel) {
  if (!has_display()) GTEST_SKIP() << "no X display (scripts/test runs the tests under xvfb-run)";
  const auto dir = demo_dir("hexpen_viewer_medial");
  auto r = run_hexpen("view '" + (dir / "two_hole_block_decomposed.step").string() + "' --medial --no-hud --frames 3" +
                      " --size 400x300 --json --journal-out '" + (dir / "mo.jou").string() + "' --screenshot '" +
                      (dir / "mo.png").string() + "'", true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  EXPECT_GT(j["triangles"].get<int>(), 10000);  // the sheets of both halves' medial objects
  const auto png = render::read_png((dir / "mo.png").string());
  // Pale flaps and coloured trimmed sheets: much of the picture is neither background nor grey.
  const int coloured = count_pixels(png, [](const std::uint8_t* p) {
    return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60;
  });
  EXPECT_GT(coloured, 2000);
  fs::remove_all(dir);
}

TEST(Viewer, HighlightsTheIdealCuttingPositions) {
  if (!has_display()) GTEST_SKIP() << "no X display (scripts/test runs the tests under xvfb-run)";
  const auto dir = demo_dir("hexpen_viewer_cuts");
  auto r = run_hexpen("view '" + (dir / "two_hole_block.step").string() + "' --cuts --no-hud --frames 3" +
                      " --size 400x300 --json --journal-out '" + (dir / "cuts.jou").string() + "' --screenshot '" +
                      (dir / "cuts.png").string() + "'", true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  EXPECT_GE(j["cut_suggestions"].get<int>(), 1);  // around the z hole, between its regions
  const auto png = render::read_png((dir / "cuts.png").string());
  // The touching sites in bright yellow over the model.
  const int yellow = count_pixels(png, [](const std::uint8_t* p) { return p[0] > 200 && p[1] > 170 && p[2] < 60; });
  EXPECT_GT(yellow, 30);
  fs::remove_all(dir);
}

TEST(Viewer, NamesTheDeviceItCannotOpen) {
  auto r = run_hexpen("view x.step --device /dev/input/event99", true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("/dev/input/event99"), std::string::npos) << r.out;
  r = run_hexpen("view x.step --device /dev/input/event99 --replay y.evemu", true);
  EXPECT_EQ(r.exit_code, 1);
}

}  // namespace
}  // namespace hexpen::test
