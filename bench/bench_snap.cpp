// Beautify plus snap of a 200-point freehand stroke on a model of about 1000 curves (a plate
// with 18 x 18 holes: 984 curves). Target (issue 5): at most 2 ms. The snap index is built once
// per model state (the pen session rebuilds it after each command), so it is timed on its own.
// Run: build/bench/bench_snap
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/perforated_plate.hpp"
#include "core/pick.hpp"
#include "core/snap_circle.hpp"
#include "core/snap_index.hpp"
#include "core/snap_line.hpp"
#include "gestures/beautify.hpp"

namespace {

using namespace hexpen;

// 18 x 18 holes of radius 3.33 every 11.1 mm on a 200 mm plate, 10 thick: the top face is z = 10.
const core::Model& plate() {
  static const core::Model model = core::make_perforated_plate(18, 200, 10);
  return model;
}
const core::SnapIndex& index() {
  static const core::SnapIndex snap_index(plate());
  return snap_index;
}

// 200 points along a curve, with a hand's jitter (0.15 mm).
template <typename F>
gestures::Stroke2D freehand(F curve) {
  std::mt19937 rng(3);
  std::normal_distribution<double> jitter(0, 0.15);
  gestures::Stroke2D s;
  for (int i = 0; i < 200; ++i) {
    const auto [x, y] = curve(i / 199.0);
    s.push_back({x + jitter(rng), y + jitter(rng), i * 5.0, 0.8});
  }
  return s;
}

const core::SnapTolerances kTolerances{5, 0.5, 4, 1};  // 6, 40 and 12 px at 0.1 mm a pixel, roughly

void BM_BuildSnapIndex(benchmark::State& state) {
  plate();  // made once, outside the timing
  for (auto _ : state) benchmark::DoNotOptimize(core::SnapIndex(plate()).size());
  state.counters["curves"] = double(index().size());
}
BENCHMARK(BM_BuildSnapIndex)->Unit(benchmark::kMillisecond);

void BM_BeautifyAndSnapLine(benchmark::State& state) {
  // Between two rows of holes (y = 100 lies between centres 94.4 and 105.6), nearly along x.
  const auto stroke = freehand([](double t) { return std::pair{20 + 160 * t, 100.3 + 0.8 * t}; });
  const int top = core::surface_nearest(plate(), {1, 1, 10}).id;
  for (auto _ : state) {
    const auto p = gestures::beautify(stroke);
    if (p.kind != gestures::PrimitiveKind::Line) state.SkipWithError("the stroke was not beautified into a line");
    const auto snap = core::snap_line(plate(), top, 1, {p.points[0].x, p.points[0].y, 10},
                                      {p.points[1].x, p.points[1].y, 10}, kTolerances, true, {}, &index());
    benchmark::DoNotOptimize(snap.a);
  }
  state.counters["curves"] = double(index().size());
}
BENCHMARK(BM_BeautifyAndSnapLine)->Unit(benchmark::kMicrosecond);

void BM_BeautifyAndSnapCircle(benchmark::State& state) {
  // Round the hole at (105.6, 105.6), radius 3.33: drawn with radius 5, centre 0.7 off.
  const auto stroke = freehand([](double t) {
    const double a = 2 * std::numbers::pi * t;
    return std::pair{106.1 + 5 * std::cos(a), 105.1 + 5 * std::sin(a)};
  });
  for (auto _ : state) {
    const auto p = gestures::beautify(stroke);
    if (p.kind != gestures::PrimitiveKind::Circle) state.SkipWithError("the stroke was not beautified into a circle");
    const auto snap = core::snap_circle(index(), {{p.cx, p.cy, 10}, {0, 0, 1}, p.radius}, kTolerances);
    if (snap.alignment != "concentric") state.SkipWithError("the circle was not made concentric");
    benchmark::DoNotOptimize(snap.circle);
  }
}
BENCHMARK(BM_BeautifyAndSnapCircle)->Unit(benchmark::kMicrosecond);

}  // namespace
