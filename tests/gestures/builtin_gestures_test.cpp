// The built-in gestures, drawn by the project's virtual hand and pen, go through a capture file,
// the evdev decoder and the stroke builder, and come out as their bound commands.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "app/pen_strokes.hpp"
#include "gestures/gesture_bindings.hpp"
#include "gestures/stroke_dataset.hpp"
#include "gestures/stroke_role.hpp"
#include "input/evemu_writer.hpp"
#include "input/replay_summary.hpp"
#include "tests/gestures/gesture_session.hpp"
#include "tests/gestures/through_a_capture.hpp"
#include "tests/gestures/virtual_hand.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::gestures {
namespace {

const std::string kTemplates = test::source_path("data/gestures/templates.tsv");
const std::string kBindings = test::source_path("data/gestures/bindings.conf");

TEST(BuiltinGestures, EveryBindingHasTemplatesAndEveryActionABinding) {
  const auto templates = read_stroke_dataset_file(kTemplates);
  const auto bindings = read_gesture_bindings_file(kBindings);
  std::map<std::string, int> count;
  for (const auto& t : templates) ++count[t.label];
  EXPECT_GE(count.size(), 10u);
  for (const auto& b : bindings.list) EXPECT_GE(count[b.gesture], 2) << b.gesture;
  for (const char* action : {"webcut", "sweep", "extend", "offset", "trim", "toggle-snapping", "accept", "cancel",
                             "undo", "redo", "imprint-merge", "mesh"}) {
    bool bound = false;
    for (const auto& b : bindings.list) bound |= action_name(b.action) == action;
    EXPECT_TRUE(bound) << action;
  }
}

TEST(BuiltinGestures, HandDrawnWithTheVirtualPenTheyRunTheirActions) {
  const auto templates = read_stroke_dataset_file(kTemplates);
  const auto bindings = read_gesture_bindings_file(kBindings);
  const auto recogniser = make_recogniser(templates, bindings);
  std::mt19937 rng(2026);
  constexpr int kDrawings = 10;
  int total = 0, right = 0;
  for (const auto& b : bindings.list) {
    const auto ideal = std::find_if(templates.begin(), templates.end(), [&](auto& t) { return t.label == b.gesture; });
    ASSERT_NE(ideal, templates.end());
    int ok = 0;
    for (int i = 0; i < kDrawings; ++i) {
      // Drawn with the barrel button: every binding must then fire.
      test::HandVariation hand{std::min(12.0, b.rotation_deg), true};
      const auto strokes = test::through_a_capture(input::draw_with_virtual_pen(test::hand_drawn(ideal->strokes, hand, rng)),
                                             b.gesture);
      const auto groups = group_gesture_strokes(strokes);
      ASSERT_EQ(groups.size(), 1u) << b.gesture << ": strokes of one gesture were split";
      MultiStroke drawing;
      for (auto k : groups[0]) drawing.push_back(strokes[k].points);
      const auto r = recogniser.recognise(drawing);
      const auto role = decide_stroke_role(r, true, bindings);
      if (role.kind == StrokeRole::Kind::Command && role.action == b.action) ++ok;
      else ADD_FAILURE() << b.gesture << " drawing " << i << ": " << role.reason;
    }
    total += kDrawings, right += ok;
  }
  RecordProperty("recognised", std::to_string(right) + "/" + std::to_string(total));
  EXPECT_GE(right, total * 97 / 100);
}

TEST(BuiltinGestures, WithoutTheButtonGeometryShapesStayGeometry) {
  const auto templates = read_stroke_dataset_file(kTemplates);
  const auto bindings = read_gesture_bindings_file(kBindings);
  const auto recogniser = make_recogniser(templates, bindings);
  std::mt19937 rng(7);
  // A line, a circle and a rectangle drawn as cuts, and an S-curve that is no gesture at all.
  MultiStroke s_curve{{}};
  for (int i = 0; i <= 60; ++i) s_curve[0].push_back({i * 2.0, 30 * std::sin(i * 0.12), i * 8.0});
  std::vector<MultiStroke> shapes{s_curve};
  for (const char* name : {"line", "circle", "rectangle"})
    for (const auto& t : templates)
      if (t.label == name) { shapes.push_back(t.strokes); break; }
  for (const auto& shape : shapes) {
    const auto strokes = test::through_a_capture(input::draw_with_virtual_pen(test::hand_drawn(shape, {10, false}, rng)), "geometry");
    ASSERT_EQ(strokes.size(), 1u);
    const auto role = decide_stroke_role(recogniser.recognise({strokes[0].points}), false, bindings);
    EXPECT_EQ(role.kind, StrokeRole::Kind::Geometry) << role.reason;
  }
}

// The committed capture is what the virtual pen draws today; HEXPEN_REGENERATE_FIXTURES=1
// rewrites it after a deliberate change to the templates, bindings or virtual hand.
TEST(BuiltinGestures, TheCommittedSessionCaptureIsTheVirtualPensDrawing) {
  const auto rec = test::gesture_session(read_stroke_dataset_file(kTemplates), read_gesture_bindings_file(kBindings));
  const auto fixture = test::source_path("tests/gestures/fixtures/gesture_session.evemu");
  const auto fresh = (std::filesystem::temp_directory_path() / "hexpen_gesture_session.evemu").string();
  {
    input::EvemuWriter writer(std::getenv("HEXPEN_REGENERATE_FIXTURES") ? fixture : fresh, rec.device);
    for (const auto& e : rec.events) writer.write(e);
  }
  if (std::getenv("HEXPEN_REGENERATE_FIXTURES")) GTEST_SKIP() << "rewrote " << fixture;
  EXPECT_TRUE(test::file_text(fixture) == test::file_text(fresh)) << fixture << " is stale: rerun with HEXPEN_REGENERATE_FIXTURES=1";
  std::filesystem::remove(fresh);
}

}  // namespace
}  // namespace hexpen::gestures
