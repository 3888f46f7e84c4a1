// Frame time of the viewer's drawing: the model's lit triangles and curves, live ink and the
// overlay, into an offscreen target the window's size, finished (glFinish) each frame. Needs an
// X display: run it under xvfb-run (Mesa llvmpipe, no GPU here).
//   xvfb-run -a build/bench/bench_render
// The model is the two-hole block tessellated finely enough for the triangle count asked.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/tessellate.hpp"
#include "core/two_hole_block.hpp"
#include "pen/camera.hpp"
#include "render/flat_painter.hpp"
#include "render/gl_context.hpp"
#include "render/scene.hpp"
#include "render/scene_painter.hpp"

namespace {

using namespace hexpen;

// The two-hole block with about `triangles` triangles (the deflection made finer until it has).
core::TriangleMesh block_with(std::size_t triangles) {
  const core::Model block = core::make_two_hole_block();
  double deflection = 0.1;
  core::TriangleMesh mesh = core::tessellate(block, deflection);
  while (mesh.triangles.size() < triangles && deflection > 1e-6) mesh = core::tessellate(block, deflection *= 0.8);
  return mesh;
}

void BM_ViewerFrame(benchmark::State& state) {
  const int w = 1200, h = 900;
  static render::GlContext context(64, 64, /*visible=*/false);  // one for the whole run
  render::OffscreenTarget target(w, h);
  const auto mesh = block_with(std::size_t(state.range(0)));
  render::ScenePainter painter(render::model_scene(mesh));
  render::FlatPainter flat;
  const auto camera = pen::framed_view("iso", {0, 0, 0}, {100, 60, 40}, double(w) / h);
  std::vector<render::InkPoint> ink;
  for (int i = 0; i < 200; ++i) ink.push_back({float(300 + 3 * i), float(450 + 100 * std::sin(i / 20.0)), float(i) / 200});
  std::vector<render::FlatVertex> overlay;
  for (auto _ : state) {
    render::clear_for_scene();
    painter.draw(camera);
    overlay.clear();
    render::append_ink_ribbon(ink, {}, overlay);
    flat.draw(overlay, w, h);
    render::finish_frame();
  }
  state.counters["triangles"] = double(mesh.triangles.size());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ViewerFrame)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
