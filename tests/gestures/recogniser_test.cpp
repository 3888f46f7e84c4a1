#include "gestures/recogniser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "gestures/recogniser_evaluation.hpp"
#include "gestures/stroke_dataset.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::gestures {
namespace {

constexpr double kPi = std::numbers::pi;

Stroke2D polyline(std::initializer_list<std::pair<double, double>> pts) {
  Stroke2D s;
  for (auto [x, y] : pts) s.push_back({x, y});
  return s;
}

Stroke2D circle(double cx, double cy, double r, double start = 0) {
  Stroke2D s;
  for (int i = 0; i <= 40; ++i) s.push_back({cx + r * std::cos(start + 2 * kPi * i / 40), cy + r * std::sin(start + 2 * kPi * i / 40)});
  return s;
}

Stroke2D transformed(const Stroke2D& s, double angle, double scale, double dx, double dy) {
  Stroke2D out;
  for (const auto& p : s)
    out.push_back({dx + scale * (p.x * std::cos(angle) - p.y * std::sin(angle)),
                   dy + scale * (p.x * std::sin(angle) + p.y * std::cos(angle))});
  return out;
}

// Screen coordinates, y down: a v opens upwards, a caret downwards.
const Stroke2D kV = polyline({{0, 0}, {5, 10}, {10, 0}});
const Stroke2D kCaret = polyline({{0, 10}, {5, 0}, {10, 10}});

Recogniser recogniser() {
  Recogniser r;
  r.add("v", {kV}, 30);
  r.add("caret", {kCaret}, 30);
  r.add("circle", {circle(0, 0, 1)}, 180);
  r.add("zigzag", {polyline({{0, 0}, {4, 10}, {8, 0}, {12, 10}, {16, 0}})}, 30);
  return r;
}

TEST(Recogniser, IgnoresPositionSizeAndDirection) {
  auto r = recogniser();
  EXPECT_EQ(r.recognise({transformed(kV, 0, 7, 300, -40)}).name, "v");
  Stroke2D backwards(kV.rbegin(), kV.rend());
  EXPECT_EQ(r.recognise({backwards}).name, "v");
  EXPECT_EQ(r.recognise({circle(50, 50, 20, 1.3)}).name, "circle");  // any start, any size
}

TEST(Recogniser, RotationIsToleratedOnlyAsFarAsTheClassAllows) {
  auto r = recogniser();
  EXPECT_EQ(r.recognise({transformed(kV, 20 * kPi / 180, 1, 0, 0)}).name, "v");
  // Turned upside down a v is a caret, not a rotated v.
  EXPECT_EQ(r.recognise({transformed(kV, kPi, 1, 0, 0)}).name, "caret");
  EXPECT_EQ(r.recognise({transformed(circle(0, 0, 1), 2.0, 3, 0, 0)}).name, "circle");
}

TEST(Recogniser, RejectsStrokesThatAreNoGesture) {
  auto r = recogniser();
  auto spiral = Stroke2D{};
  for (int i = 0; i < 60; ++i) spiral.push_back({i * std::cos(i * 0.3), i * std::sin(i * 0.3)});
  auto result = r.recognise({spiral});
  EXPECT_TRUE(result.name.empty()) << result.best << " " << result.score;
  EXPECT_FALSE(result.best.empty());
  EXPECT_LT(result.score, 0.9);
  EXPECT_TRUE(r.recognise({}).name.empty());
}

TEST(Recogniser, JoinsTheStrokesOfAMultistrokeGesture) {
  Recogniser r;
  r.add("x", {polyline({{0, 0}, {10, 10}}), polyline({{10, 0}, {0, 10}})});
  r.add("line", {polyline({{0, 0}, {10, 10}})});
  EXPECT_EQ(r.recognise({polyline({{0, 0}, {10, 10}}), polyline({{10, 0}, {0, 10}})}).name, "x");
}

TEST(Recogniser, TotalTurningTellsAnAngularCurlyBraceFromASquareBracket) {
  Recogniser r;
  r.add("left_sq_bracket", {polyline({{10, 0}, {0, 0}, {0, 20}, {10, 20}})});
  r.add("left_curly_brace", {polyline({{10, 0}, {5, 1}, {4, 4}, {4, 8}, {0, 10}, {4, 12}, {4, 16}, {5, 19}, {10, 20}})});
  // Square corners and a small sharp nub: point by point nearer the bracket (0.96 against
  // 0.94), but it turns about three half turns as a brace does, not one.
  const auto drawn = polyline({{10, 0}, {2, 0}, {2, 9}, {0, 10}, {2, 11}, {2, 20}, {10, 20}});
  EXPECT_EQ(r.recognise({drawn}).best, "left_curly_brace");
}

TEST(Recogniser, TallAndWideDrawingsOfAShapeMeetHalfWay) {
  Recogniser r;
  r.add("triangle", {polyline({{0, 10}, {8, 0}, {16, 10}, {0, 10}})}, 180);
  r.add("delete_mark", {polyline({{0, 0}, {10, 14}, {10, 0}, {0, 14}})}, 30);
  // A triangle drawn tall and narrow, as one of the $1 set's subjects draws them all: 0.79
  // when matched at its own aspect, 0.89 half stretched.
  const auto tall = r.recognise({polyline({{0, 16}, {4, 0}, {8, 16}, {0, 16}})});
  EXPECT_EQ(tall.best, "triangle");
  EXPECT_GT(tall.score, 0.85);
}

TEST(Recogniser, RecognisesTheDollarOneSetWithThreeTemplatesPerClass) {
  const auto path = test::shared_data("gestures/dollar1_unistroke.tsv");
  HEXPEN_REQUIRE_SHARED(path);
  EvaluationOptions options;
  options.templates_per_class = 3;
  const auto e = evaluate_recogniser(read_stroke_dataset_file(path), options);
  EXPECT_EQ(e.tested, 5280u - 11 * 3 * 16 * 3);  // 3 templates per class, subject and speed
  const double accuracy = e.accuracy();
  RecordProperty("accuracy", std::to_string(accuracy));
  EXPECT_GT(accuracy, 0.985);  // measured 0.992 (`hexpen gestures eval ... -k 3`)
}

TEST(Recogniser, RecognisesOtherSubjectsOfTheDollarOneSet) {
  const auto path = test::shared_data("gestures/dollar1_unistroke.tsv");
  HEXPEN_REQUIRE_SHARED(path);
  EvaluationOptions options;
  options.protocol = EvaluationProtocol::UserIndependent;
  options.templates_per_class = 10;
  // As data/gestures/bindings.conf binds the closed shapes: drawn from any starting point.
  for (const char* closed : {"circle", "triangle", "rectangle"}) options.bindings.list.push_back({closed, 180});
  const auto e = evaluate_recogniser(read_stroke_dataset_file(path), options);
  EXPECT_EQ(e.tested, 5280u);
  // Measured 0.9903 (`... --protocol user-independent -k 10`), seeds 1-8 0.9864-0.9943; the goal is 0.99.
  EXPECT_GT(e.accuracy(), 0.985);
  EXPECT_EQ(e.microseconds.size(), e.tested);
}

TEST(Recogniser, BadStrokesAreNoGesture) {
  auto r = recogniser();
  const double nan = std::nan(""), huge = 1e300;
  EXPECT_TRUE(r.recognise({{}}).name.empty());
  EXPECT_TRUE(r.recognise({polyline({{3, 4}})}).name.empty());
  EXPECT_TRUE(r.recognise({polyline({{3, 4}, {3, 4}, {3, 4}})}).name.empty());
  EXPECT_TRUE(r.recognise({polyline({{0, 0}, {nan, 1}, {2, 2}})}).name.empty());
  EXPECT_EQ(r.recognise({polyline({{0, 0}, {5 * huge, 10 * huge}, {10 * huge, 0}})}).name, "v");
  EXPECT_TRUE(r.recognise({polyline({{-huge, huge}, {huge, -huge}, {1, 0}})}).score <= 1);
}

}  // namespace
}  // namespace hexpen::gestures
