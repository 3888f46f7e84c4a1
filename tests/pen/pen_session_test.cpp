// A captured pen session, end to end: the project's virtual hand and pen draw on the two-hole
// block seen from the top (a stroke between the holes, an alpha, a triangle and a rectangle with
// the barrel button); the capture goes through the input layer, the gesture-or-geometry rule,
// the projection onto the model and the commands, to two merged halves and their hex mesh.
#include "pen/pen_session.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <fstream>
#include <numbers>
#include <sstream>

#include "app/pen_strokes.hpp"
#include "core/cad_io.hpp"
#include "core/two_hole_block.hpp"
#include "gestures/stroke_dataset.hpp"
#include "input/evemu_writer.hpp"
#include "input/replay_summary.hpp"
#include "input/tablet_mapping.hpp"
#include "tests/gestures/virtual_hand.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::pen {
namespace {

namespace fs = std::filesystem;

constexpr Viewport kViewport{1200, 900};
const std::string kFixture = "data/demo/two_hole_block_session.evemu";

Camera top_view() {
  return framed_view("top", {0, 0, 0}, {100, 60, 40}, double(kViewport.width) / kViewport.height);
}

const gestures::LabelledSample& template_of(const std::vector<gestures::LabelledSample>& all, const std::string& name) {
  for (const auto& t : all)
    if (t.label == name) return t;
  throw std::runtime_error("no template " + name);
}

// The session as the virtual pen draws it on a 224 x 140 mm tablet mapped to the window.
input::EvdevRecording drawn_session() {
  const auto templates = gestures::read_stroke_dataset_file(test::source_path("data/gestures/templates.tsv"));
  const input::TabletMapping mapping(224, 140, {0, 0, double(kViewport.width), double(kViewport.height)});
  const Camera cam = top_view();
  std::vector<input::VirtualPenStroke> strokes;
  // 1. Geometry: a slightly wavy line across the top face at x = 50, from off the front edge to
  //    off the back edge, without the button.
  input::VirtualPenStroke line;
  for (int i = 0; i <= 60; ++i) {
    const double t = i / 60.0;
    const Eigen::Vector3d px = cam.project({50 + 0.6 * std::sin(t * 7), -8 + 76 * t, 40}, kViewport.width, kViewport.height);
    const auto [x, y] = mapping.unmap({px.x(), px.y()});
    line.path.push_back({x, y});
  }
  strokes.push_back(line);
  // 2. An alpha (webcut, no button), 3. a triangle (imprint and merge) and 4. a rectangle (mesh),
  //    both with the barrel button, drawn by the virtual hand.
  std::mt19937 rng(16);
  for (auto [name, barrel] : {std::pair{"alpha", false}, {"triangle", true}, {"rectangle", true}}) {
    auto drawn = test::hand_drawn(template_of(templates, name).strokes, {8, barrel}, rng);
    strokes.insert(strokes.end(), drawn.begin(), drawn.end());
  }
  input::VirtualPenOptions options;
  options.pause_s = 0.8;
  options.speed_mm_s = 200;
  return input::draw_with_virtual_pen(strokes, options);
}

TEST(PenSession, TheCommittedSessionCaptureIsTheVirtualPensDrawing) {
  const auto rec = drawn_session();
  const auto fixture = test::source_path(kFixture);
  const auto fresh = (fs::temp_directory_path() / ("hexpen_pen_session_" + std::to_string(getpid()) + ".evemu")).string();
  {
    input::EvemuWriter writer(std::getenv("HEXPEN_REGENERATE_FIXTURES") ? fixture : fresh, rec.device);
    for (const auto& e : rec.events) writer.write(e);
  }
  if (std::getenv("HEXPEN_REGENERATE_FIXTURES")) GTEST_SKIP() << "rewrote " << fixture;
  EXPECT_TRUE(test::file_text(fixture) == test::file_text(fresh)) << fixture << " is stale: rerun with HEXPEN_REGENERATE_FIXTURES=1";
  fs::remove(fresh);
}

// The two-hole block imported into a session of its own in a temporary folder, and a pen
// session on it seen through `camera`, with the built-in gestures.
struct BlockPenSession {
  fs::path dir;
  std::optional<core::Session> session;
  std::optional<PenSession> pen;
  BlockPenSession(const std::string& name, const Camera& camera)
      : dir(fs::temp_directory_path() / ("hexpen_pen_" + name + "_" + std::to_string(getpid()))) {
    fs::create_directories(dir);
    core::export_step(core::make_two_hole_block(), (dir / "block.step").string());
    session.emplace((dir / "session.jou").string(), dir.string());
    session->execute("import \"block.step\"");
    const auto bindings = gestures::read_gesture_bindings_file(test::source_path("data/gestures/bindings.conf"));
    const auto templates = gestures::read_stroke_dataset_file(test::source_path("data/gestures/templates.tsv"));
    pen.emplace(*session, camera, kViewport, gestures::make_recogniser(templates, bindings), bindings);
  }
  ~BlockPenSession() {
    pen.reset();
    session.reset();
    fs::remove_all(dir);
  }
};

TEST(PenSession, TheCapturedSessionCutsMergesAndMeshesTheBlock) {
  BlockPenSession block("captured", top_view());
  core::Session& session = *block.session;
  PenSession& pen = *block.pen;
  const fs::path& dir = block.dir;

  const auto replay = input::replay_recording(test::source_path(kFixture), input::RecordingFormat::Auto, true);
  const auto& device = replay.devices.at(0);
  const input::TabletMapping mapping(device.width_mm, device.height_mm,
                                     {0, 0, double(kViewport.width), double(kViewport.height)});
  std::vector<gestures::DrawnStroke> strokes;
  for (const auto& s : device.stroke_list) strokes.push_back(app::drawn_stroke(s));
  std::vector<StrokeOutcome> outcomes;
  for (const auto& g : captured_gestures(strokes, mapping)) outcomes.push_back(pen.handle(g.pixels, g.barrel));
  ASSERT_EQ(outcomes.size(), 4u);
  EXPECT_EQ(outcomes[0].role, "geometry") << outcomes[0].message;
  EXPECT_EQ(outcomes[0].primitive, "line");
  EXPECT_EQ(outcomes[0].volume, 1);
  EXPECT_EQ(outcomes[1].action, "webcut") << outcomes[1].message;
  ASSERT_EQ(outcomes[1].commands.size(), 1u) << outcomes[1].message;
  EXPECT_EQ(outcomes[1].commands[0].rfind("webcut volume 1 with sheet swept from polyline", 0), 0u);
  EXPECT_EQ(outcomes[2].action, "imprint-merge") << outcomes[2].message;
  EXPECT_EQ(outcomes[3].action, "mesh") << outcomes[3].message;
  EXPECT_EQ(session.model().volumes().size(), 2u);
  EXPECT_EQ(session.model().topology().shared_surfaces, 1);
  ASSERT_TRUE(pen.last_mesh());
  EXPECT_EQ(pen.last_mesh()->nonconformal_surfaces, 0);
  EXPECT_EQ(pen.last_mesh()->mesh.blocks.size(), 2u);  // both halves swept
  EXPECT_GT(pen.last_mesh()->quality.min, 0.5);
  // The journal on disk replays the session: the stroke's cut, imprint, merge.
  std::ifstream journal(dir / "session.jou");
  std::vector<std::string> lines;
  for (std::string l; std::getline(journal, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[2], "imprint volume all");
  EXPECT_EQ(lines[3], "merge volume all");
}

TEST(PenSession, ACircleDrawnRoundAHoleCutsTheRingConcentricWithIt) {
  const Camera cam = top_view();
  BlockPenSession fixture("circle", cam);
  core::Session& block = *fixture.session;
  PenSession& pen = *fixture.pen;
  // A wobbly freehand circle of radius 16 round the z hole (radius 10 about (25, 30)), its centre
  // drawn 2.5 off.
  gestures::Stroke2D circle;
  for (int i = 0; i <= 90; ++i) {
    const double t = 2 * std::numbers::pi * i / 88;  // a little past closed, as hands do
    const double r = 16 + 0.3 * std::sin(5 * t);
    const Eigen::Vector3d px = cam.project({27 + r * std::cos(t), 28.5 + r * std::sin(t), 40}, kViewport.width, kViewport.height);
    circle.push_back({px.x(), px.y(), i * 8.0, 0.7});
  }
  const auto drawn = pen.handle({circle}, false);
  EXPECT_EQ(drawn.role, "geometry") << drawn.message;
  EXPECT_EQ(drawn.primitive, "circle") << drawn.message;
  EXPECT_NE(drawn.message.find("concentric with curve"), std::string::npos) << drawn.message;
  const auto cut = pen.cut_command();
  ASSERT_TRUE(cut.has_value());
  EXPECT_NE(cut->find("swept from circle centre 25 30 40 axis 0 0 1 radius"), std::string::npos) << *cut;
  const double before = block.model().total_volume();
  const auto done = pen.perform(gestures::GestureAction::Webcut);
  ASSERT_EQ(done.commands.size(), 1u) << done.message;
  EXPECT_EQ(block.model().volumes().size(), 2u) << done.message;  // the ring and the rest
  EXPECT_NEAR(block.model().total_volume(), before, 1e-6 * before);
}

TEST(PenSession, ACircleDrawnRoundAHoleSeenAtAnAngleIsAnEllipseOnScreenAndTheCircleOnTheModel) {
  const Camera cam = framed_view("iso", {0, 0, 0}, {100, 60, 40}, double(kViewport.width) / kViewport.height);
  BlockPenSession fixture("ellipse", cam);
  PenSession& pen = *fixture.pen;
  // A circle of radius 15 on the top face round the z hole (radius 10 about (25, 30)), drawn
  // 2 off centre: seen from 25 degrees above, a flat oval on the screen.
  auto drawn_round = [&](double rx, double ry) {
    gestures::Stroke2D stroke;
    for (int i = 0; i <= 90; ++i) {
      const double t = 2 * std::numbers::pi * i / 88;
      const Eigen::Vector3d px = cam.project({27 + rx * std::cos(t), 29 + ry * std::sin(t), 40}, kViewport.width, kViewport.height);
      stroke.push_back({px.x(), px.y(), i * 8.0, 0.7});
    }
    return stroke;
  };
  const auto drawn = pen.handle({drawn_round(15, 15)}, false);
  EXPECT_EQ(drawn.primitive, "ellipse") << drawn.message;
  EXPECT_NE(drawn.message.find("round on the model"), std::string::npos) << drawn.message;
  EXPECT_NE(drawn.message.find("concentric with curve"), std::string::npos) << drawn.message;
  const auto cut = pen.cut_command();
  ASSERT_TRUE(cut.has_value());
  EXPECT_NE(cut->find("swept from circle centre 25 30 40 axis 0 0 1 radius"), std::string::npos) << *cut;
  // An oval on the model too, 32 by 24, round the hole: taken for the circle it was drawn round.
  const auto oval = pen.handle({drawn_round(16, 12)}, false);
  EXPECT_EQ(oval.primitive, "ellipse") << oval.message;
  EXPECT_NE(oval.message.find("taken for the circle it was drawn round"), std::string::npos) << oval.message;
  // An oval away from any hole stays the oval drawn.
  gestures::Stroke2D away;
  for (int i = 0; i <= 90; ++i) {
    const double t = 2 * std::numbers::pi * i / 88;
    const Eigen::Vector3d px = cam.project({62 + 20 * std::cos(t), 30 + 8 * std::sin(t), 40}, kViewport.width, kViewport.height);
    away.push_back({px.x(), px.y(), i * 8.0, 0.7});
  }
  const auto kept = pen.handle({away}, false);
  EXPECT_EQ(kept.primitive, "ellipse") << kept.message;
  EXPECT_NE(kept.message.find("kept as drawn"), std::string::npos) << kept.message;
}

TEST(PenSession, GesturesWithNothingToActOnSaySo) {
  core::Session session;
  session.execute("brick x 10 y 10 z 10");
  const auto bindings = gestures::read_gesture_bindings_file(test::source_path("data/gestures/bindings.conf"));
  const auto templates = gestures::read_stroke_dataset_file(test::source_path("data/gestures/templates.tsv"));
  PenSession pen(session, framed_view("iso", {-5, -5, -5}, {5, 5, 5}, 4.0 / 3), kViewport,
                 gestures::make_recogniser(templates, bindings), bindings);
  auto alpha = template_of(templates, "alpha").strokes;
  for (auto& s : alpha)
    for (auto& p : s) p.x = 300 + 2 * p.x, p.y = 300 + 2 * p.y;
  const auto o = pen.handle(alpha, false);
  EXPECT_EQ(o.action, "webcut");
  EXPECT_TRUE(o.commands.empty());
  EXPECT_NE(o.message.find("draw a stroke on the model first"), std::string::npos) << o.message;
  EXPECT_EQ(session.model().volumes().size(), 1u);
}

}  // namespace
}  // namespace hexpen::pen
