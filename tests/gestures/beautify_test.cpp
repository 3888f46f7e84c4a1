#include "gestures/beautify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "gestures/fit_circle.hpp"
#include "gestures/fit_ellipse.hpp"
#include "gestures/fit_line.hpp"
#include "gestures/stroke_dataset.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::gestures {
namespace {

constexpr double kPi = std::numbers::pi;

// A hand-like stroke: points along a curve with a little jitter, at 10 ms steps.
template <typename F>
Stroke2D drawn(F curve, int n, double jitter, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, jitter);
  Stroke2D s;
  for (int i = 0; i < n; ++i) {
    auto [x, y] = curve(double(i) / (n - 1));
    s.push_back({x + noise(rng), y + noise(rng), i * 10.0, 1.0});
  }
  return s;
}

TEST(FitLine, FindsThePrincipalAxis) {
  auto f = fit_line(drawn([](double t) { return std::pair{100 * t, 50 * t}; }, 50, 0));
  EXPECT_NEAR(std::abs(f.dx * 1 + f.dy * 0.5) / std::hypot(1, 0.5), 1, 1e-9);
  EXPECT_NEAR(f.rms, 0, 1e-9);
}

TEST(FitCircle, RecoversCentreAndRadiusFromAnArc) {
  auto arc = drawn([](double t) { return std::pair{30 + 20 * std::cos(t * kPi / 2), -5 + 20 * std::sin(t * kPi / 2)}; }, 40, 0);
  auto f = fit_circle(arc);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.cx, 30, 1e-6);
  EXPECT_NEAR(f.cy, -5, 1e-6);
  EXPECT_NEAR(f.radius, 20, 1e-6);
  EXPECT_FALSE(fit_circle({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).ok);  // collinear
}

TEST(FitEllipse, RecoversAxesAndRotation) {
  auto e = drawn([](double t) {
    double a = 2 * kPi * t, c = std::cos(0.5), s = std::sin(0.5);
    double x = 40 * std::cos(a), y = 15 * std::sin(a);
    return std::pair{10 + c * x - s * y, 20 + s * x + c * y};
  }, 80, 0);
  auto f = fit_ellipse(e);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.cx, 10, 1e-6);
  EXPECT_NEAR(f.a, 40, 1e-6);
  EXPECT_NEAR(f.b, 15, 1e-6);
  EXPECT_NEAR(std::remainder(f.rotation - 0.5, kPi), 0, 1e-6);
}

TEST(Beautify, TellsTheSixPrimitivesApart) {
  const double j = 0.4;  // 0.4 units of jitter on strokes 100 units across
  EXPECT_EQ(beautify(drawn([](double t) { return std::pair{100 * t, 30 * t}; }, 60, j)).kind, PrimitiveKind::Line);
  EXPECT_EQ(beautify(drawn([](double t) { return std::pair{50 * std::cos(t * kPi), 50 * std::sin(t * kPi)}; }, 60, j)).kind,
            PrimitiveKind::Arc);
  EXPECT_EQ(beautify(drawn([](double t) { return std::pair{40 * std::cos(2 * kPi * t), 40 * std::sin(2 * kPi * t)}; }, 80, j)).kind,
            PrimitiveKind::Circle);
  EXPECT_EQ(beautify(drawn([](double t) { return std::pair{60 * std::cos(2 * kPi * t), 20 * std::sin(2 * kPi * t)}; }, 80, j)).kind,
            PrimitiveKind::Ellipse);
  auto l_shape = drawn([](double t) { return t < 0.5 ? std::pair{0.0, 100 * (0.5 - t) * 2} : std::pair{100 * (t - 0.5) * 2, 0.0}; }, 61, j);
  auto poly = beautify(l_shape);
  EXPECT_EQ(poly.kind, PrimitiveKind::Polyline);
  EXPECT_EQ(poly.points.size(), 3u);
  // A smooth wave: no corner, no line, no arc.
  EXPECT_EQ(beautify(drawn([](double t) { return std::pair{100 * t, 15 * std::sin(2 * kPi * t)}; }, 80, j)).kind,
            PrimitiveKind::Spline);
}

TEST(Beautify, ALineComesOutStraightBetweenItsEnds) {
  auto p = beautify(drawn([](double t) { return std::pair{100 * t, 0.0}; }, 60, 0.5));
  ASSERT_EQ(p.kind, PrimitiveKind::Line);
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_NEAR(p.points[0].y, p.points[1].y, 1.0);  // within 0.6 degrees of the true direction
  EXPECT_LT(p.residual, 0.01);
}

TEST(Beautify, DropsLightPenHooksAtTheEnds) {
  // A straight stroke with a hook at the start drawn with almost no pressure.
  Stroke2D s;
  for (int i = 0; i < 5; ++i) s.push_back({-5.0 + i, 5.0 - i, i * 10.0, 0.05});
  for (int i = 0; i <= 50; ++i) s.push_back({2.0 * i, 0, 50 + i * 10.0, 0.8});
  EXPECT_EQ(beautify(s).kind, PrimitiveKind::Line);
}

TEST(Beautify, AHookAtAnEndIsCutOffNotMadeASegment) {
  // A line whose last 6 % flicks sideways as the pen lifts (no pressure to tell).
  auto s = drawn([](double t) { return t < 0.94 ? std::pair{100 * t, 0.0} : std::pair{94.0, 100 * (t - 0.94)}; }, 80, 0.2);
  for (auto& p : s) p.pressure = 0;
  const auto p = beautify(s);
  EXPECT_EQ(p.kind, PrimitiveKind::Line);
  EXPECT_NEAR(p.points[1].x, 94, 2);
}

TEST(Beautify, AQuickFlickThatDoublesBackIsAHookThoughLonger) {
  // A line whose last 18 % turns back sharply (150 degrees) as a quick hand lifts the pen.
  auto flick = drawn([](double t) {
    if (t < 0.82) return std::pair{100 * t / 0.82, 0.0};
    const double u = (t - 0.82) / 0.18, a = 150 * kPi / 180;
    return std::pair{100 - 22 * u * std::cos(kPi - a), 22 * u * std::sin(kPi - a)};
  }, 90, 0.2);
  for (auto& p : flick) p.pressure = 0;
  const auto line = beautify(flick);
  EXPECT_EQ(line.kind, PrimitiveKind::Line);
  EXPECT_NEAR(std::max(line.points[0].x, line.points[1].x), 100, 4);
  // An arrow's barbs turn as sharply, but the stroke has corners between them: all are kept.
  const std::vector<std::pair<double, double>> arrow = {{0, 0}, {100, 0}, {82, 12}, {100, 0}, {82, -12}};
  auto arrow_stroke = drawn([&](double t) {
    const double at = t * 4, k = std::min(std::floor(at), 3.0), u = at - k;
    const auto [x0, y0] = arrow[std::size_t(k)];
    const auto [x1, y1] = arrow[std::size_t(k) + 1];
    return std::pair{x0 + u * (x1 - x0), y0 + u * (y1 - y0)};
  }, 120, 0.1);
  const auto barbs = beautify(arrow_stroke);
  EXPECT_EQ(barbs.kind, PrimitiveKind::Polyline);
  EXPECT_GE(barbs.points.size(), 4u);
}

TEST(Beautify, ALineDrawnBackOverItselfIsStillALine) {
  // Out to 100 and back to 70: the reversal is a corner, but every point lies on the line.
  auto s = drawn([](double t) { return std::pair{t < 0.77 ? 130 * t : 100 - 130 * (t - 0.77), 0.0}; }, 80, 0.2);
  const auto p = beautify(s);
  ASSERT_EQ(p.kind, PrimitiveKind::Line);
  EXPECT_NEAR(std::abs(p.points[1].x - p.points[0].x), 100, 4);  // the extent (smoothing rounds the tip), not end to end
}

TEST(Beautify, ALineBowsALittleAndStaysALine) {
  // 20 degrees of arc over its length: a hand's line, not an arc the user meant.
  auto bowed = drawn([](double t) { const double a = (t - 0.5) * 20 * kPi / 180;
                                    return std::pair{287 * std::sin(a), 287 * std::cos(a)}; }, 60, 0.2);
  EXPECT_EQ(beautify(bowed).kind, PrimitiveKind::Line);
  // 40 degrees, as letters' strokes drawn quickly bow (MMG set): still a line.
  auto quick = drawn([](double t) { const double a = (t - 0.5) * 40 * kPi / 180;
                                    return std::pair{143 * std::sin(a), 143 * std::cos(a)}; }, 60, 0.2);
  EXPECT_EQ(beautify(quick).kind, PrimitiveKind::Line);
  auto arc = drawn([](double t) { const double a = (t - 0.5) * 60 * kPi / 180;
                                  return std::pair{100 * std::sin(a), 100 * std::cos(a)}; }, 60, 0.2);
  EXPECT_EQ(beautify(arc).kind, PrimitiveKind::Arc);
}

TEST(Beautify, ACircleDrawnSquashedIsStillACircleAndAFlatOvalAnEllipse) {
  auto oval = [](double a, double b) {
    return drawn([=](double t) { return std::pair{a * std::cos(2 * kPi * t), b * std::sin(2 * kPi * t)}; }, 90, 0.3);
  };
  const auto squashed = beautify(oval(40, 30));
  ASSERT_EQ(squashed.kind, PrimitiveKind::Circle);
  EXPECT_NEAR(squashed.radius, std::sqrt(40.0 * 30), 1.5);  // the circle of the oval's area
  EXPECT_NEAR(squashed.cx, 0, 1);
  EXPECT_EQ(beautify(oval(40, 22)).kind, PrimitiveKind::Ellipse);
}

TEST(Beautify, ACircleThatOverlapsOrFallsShortIsClosed) {
  for (double turns : {0.9, 1.12}) {
    auto s = drawn([&](double t) { return std::pair{40 * std::cos(2 * kPi * turns * t), 40 * std::sin(2 * kPi * turns * t)}; },
                   90, 0.3);
    EXPECT_EQ(beautify(s).kind, PrimitiveKind::Circle) << turns << " turns";
  }
  // A third of the way round is an arc.
  auto arc = drawn([](double t) { return std::pair{40 * std::cos(2 * kPi * t / 3), 40 * std::sin(2 * kPi * t / 3)}; }, 60, 0.3);
  EXPECT_EQ(beautify(arc).kind, PrimitiveKind::Arc);
}

TEST(Beautify, AHandDrawnPolylineKeepsItsCornersThoughItsSidesWaver) {
  // A check mark whose long side bows by 5 % of its length (6 units over 122).
  auto check = drawn([](double t) {
    if (t < 0.3) return std::pair{30 * t / 0.3, -30 * t / 0.3};
    const double u = (t - 0.3) / 0.7;
    return std::pair{30 + 70 * u, -30 + 100 * u - 6 * std::sin(kPi * u)};
  }, 80, 0.3);
  const auto p = beautify(check);
  EXPECT_EQ(p.kind, PrimitiveKind::Polyline);
  EXPECT_EQ(p.points.size(), 3u);
}

TEST(Beautify, OnTheDollarOneSetChecksWithBowedArmsArePolylinesAndBracesStayCurves) {
  const auto path = test::shared_data("gestures/dollar1_unistroke.tsv");
  HEXPEN_REQUIRE_SHARED(path);
  std::map<std::string, std::pair<int, int>> as_meant;  // class -> (as meant, samples)
  for (const auto& sample : read_stroke_dataset_file(path)) {
    const bool brace = sample.label.find("curly_brace") != std::string::npos;
    if (sample.label != "check" && sample.label != "v" && !brace) continue;
    const auto kind = beautify(sample.strokes.at(0)).kind;
    auto& [right, all] = as_meant[sample.label];
    right += kind == (brace ? PrimitiveKind::Spline : PrimitiveKind::Polyline);
    ++all;
  }
  auto share = [&](const std::string& label) { return double(as_meant[label].first) / as_meant[label].second; };
  // Measured 0.921, 0.985, 0.918, 0.906 (`hexpen strokes classify ...dollar1_unistroke.tsv`);
  // checks were 0.752 when a bowed arm had to be as straight as any polyline's side, 0.933
  // before a sharp turn at 15 % of the length counted as a hook.
  EXPECT_GT(share("check"), 0.91);
  EXPECT_GT(share("v"), 0.97);
  EXPECT_GT(share("left_curly_brace"), 0.9);
  EXPECT_GT(share("right_curly_brace"), 0.89);
}

TEST(Beautify, OnTheMmgSetLettersStrokesAreLinesAndNullsCirclesAndLines) {
  const auto path = test::shared_data("gestures/mmg_pen.tsv");
  HEXPEN_REQUIRE_SHARED(path);
  const std::set<std::string> letters = {"H", "I", "N", "T", "X", "asterisk", "line"};
  int lines = 0, letter_samples = 0, nulls = 0, null_samples = 0;
  for (const auto& sample : read_stroke_dataset_file(path)) {
    std::multiset<PrimitiveKind> kinds;
    for (const auto& stroke : sample.strokes) kinds.insert(beautify(stroke).kind);
    if (letters.count(sample.label)) {
      lines += kinds.count(PrimitiveKind::Line) == kinds.size(), ++letter_samples;
    } else if (sample.label == "null") {
      nulls += kinds == std::multiset{PrimitiveKind::Line, PrimitiveKind::Circle}, ++null_samples;
    }
  }
  // Measured 0.987 and 0.813 (`hexpen strokes classify ...mmg_pen.tsv`): a null drawn as a flat
  // oval (minor axis under 0.65 of the major) is an ellipse, which is what it looks like.
  EXPECT_GT(double(lines) / letter_samples, 0.98);
  EXPECT_GT(double(nulls) / null_samples, 0.79);
}

TEST(Beautify, TheSeedRuleIsKeptForComparison) {
  EXPECT_EQ(seed_rule_classify(drawn([](double t) { return std::pair{100 * t, 0.0}; }, 20, 0)), PrimitiveKind::Line);
  EXPECT_EQ(seed_rule_classify(drawn([](double t) { return std::pair{std::cos(2 * kPi * t), std::sin(2 * kPi * t)}; }, 40, 0)),
            PrimitiveKind::Circle);
  EXPECT_EQ(seed_rule_classify(drawn([](double t) { return std::pair{100 * t, 30 * std::sin(kPi * t)}; }, 40, 0)),
            PrimitiveKind::Spline);
}

TEST(Beautify, SurvivesDegenerateStrokes) {
  EXPECT_EQ(beautify({}).kind, PrimitiveKind::Line);
  EXPECT_EQ(beautify({{1, 1}}).kind, PrimitiveKind::Line);
  EXPECT_EQ(beautify({{1, 1}, {1, 1}, {1, 1}}).kind, PrimitiveKind::Line);
}

}  // namespace
}  // namespace hexpen::gestures
