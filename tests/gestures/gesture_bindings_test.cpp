#include "gestures/gesture_bindings.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "gestures/stroke_role.hpp"

namespace hexpen::gestures {
namespace {

GestureBindings parse(const std::string& text) {
  std::istringstream in(text);
  return read_gesture_bindings(in, "test.conf");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "";
}

TEST(GestureBindings, ReadsOneBindingPerLineWithComments) {
  const auto b = parse("# comment\nalpha 30 webcut always  # trailing\n\ncircle 180 toggle-snapping button\n");
  ASSERT_EQ(b.list.size(), 2u);
  EXPECT_EQ(b.find("alpha")->action, GestureAction::Webcut);
  EXPECT_TRUE(b.find("alpha")->without_button);
  EXPECT_EQ(b.find("circle")->rotation_deg, 180);
  EXPECT_FALSE(b.find("circle")->without_button);
  EXPECT_EQ(b.find("v"), nullptr);
}

TEST(GestureBindings, NamesTheLineOfABadBinding) {
  EXPECT_EQ(error_of("alpha 30 webcut\n"), "test.conf:1: expected GESTURE ROTATION ACTION WHEN, got 3 words");
  EXPECT_EQ(error_of("\nalpha 30 explode always\n"), "test.conf:2: unknown action 'explode'");
  EXPECT_EQ(error_of("alpha 200 webcut always\n"), "test.conf:1: rotation '200' is not a number of degrees from 0 to 180");
  EXPECT_EQ(error_of("alpha nan webcut always\n"), "test.conf:1: rotation 'nan' is not a number of degrees from 0 to 180");
  EXPECT_EQ(error_of("alpha 30 webcut sometimes\n"), "test.conf:1: WHEN must be 'always' or 'button', not 'sometimes'");
  EXPECT_EQ(error_of("alpha 30 webcut always\nalpha 30 undo button\n"), "test.conf:2: gesture 'alpha' is bound twice");
}

TEST(GestureBindings, EveryActionHasAName) {
  for (auto a : {GestureAction::Webcut, GestureAction::Sweep, GestureAction::Extend, GestureAction::Offset,
                 GestureAction::Trim, GestureAction::ToggleSnapping, GestureAction::Accept, GestureAction::Cancel,
                 GestureAction::Undo, GestureAction::Redo, GestureAction::ImprintMerge, GestureAction::Mesh})
    EXPECT_EQ(parse_action(action_name(a)), a);
}

// The gesture-or-geometry rule, case by case.
class StrokeRoleRule : public ::testing::Test {
 protected:
  GestureBindings bindings = parse("alpha 30 webcut always\nline 180 sweep button\n");
  static Recognition seen(const std::string& name, double score) { return {score >= 0.9 ? name : "", score, name}; }
};

TEST_F(StrokeRoleRule, WithTheButtonARecognisedGestureRunsItsAction) {
  auto role = decide_stroke_role(seen("line", 0.93), true, bindings);
  EXPECT_EQ(role.kind, StrokeRole::Kind::Command);
  EXPECT_EQ(role.action, GestureAction::Sweep);
}

TEST_F(StrokeRoleRule, WithTheButtonAnUnrecognisedStrokeDoesNothing) {
  EXPECT_EQ(decide_stroke_role(seen("line", 0.6), true, bindings).kind, StrokeRole::Kind::Ignored);
  EXPECT_EQ(decide_stroke_role(seen("pigtail", 0.99), true, bindings).kind, StrokeRole::Kind::Ignored);  // unbound
}

TEST_F(StrokeRoleRule, WithoutTheButtonOnlyConfidentAlwaysGesturesAreCommands) {
  EXPECT_EQ(decide_stroke_role(seen("alpha", 0.97), false, bindings).kind, StrokeRole::Kind::Command);
  EXPECT_EQ(decide_stroke_role(seen("alpha", 0.92), false, bindings).kind, StrokeRole::Kind::Geometry);
  EXPECT_EQ(decide_stroke_role(seen("line", 0.99), false, bindings).kind, StrokeRole::Kind::Geometry);
  EXPECT_EQ(decide_stroke_role(Recognition{}, false, bindings).kind, StrokeRole::Kind::Geometry);
}

TEST(GestureStrokeGrouping, JoinsQuickBarrelStrokesOnly) {
  auto stroke = [](double t0, double t1, bool barrel) { return DrawnStroke{{{0, 0, t0}, {1, 1, t1}}, barrel}; };
  const auto groups = group_gesture_strokes({stroke(0, 100, true), stroke(300, 400, true), stroke(2000, 2100, true),
                                             stroke(2200, 2300, false), stroke(2400, 2500, false)});
  ASSERT_EQ(groups.size(), 4u);
  EXPECT_EQ(groups[0], (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(groups[1], (std::vector<std::size_t>{2}));
  EXPECT_EQ(groups[3], (std::vector<std::size_t>{4}));
}

}  // namespace
}  // namespace hexpen::gestures
