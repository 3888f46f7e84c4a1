// Frame time of the viewer's drawing, into an offscreen target the window's size, finished
// (glFinish) each frame: a frame that draws the model (lit triangles and curves) and the ink,
// and a frame that only adds ink over the model drawn before. Needs an
// X display: run it under xvfb-run (Mesa llvmpipe, no GPU here).
//   xvfb-run -a build/bench/bench_render
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "core/tessellate.hpp"
#include "core/two_hole_block.hpp"
#include "pen/camera.hpp"
#include "render/flat_painter.hpp"
#include "render/gl_context.hpp"
#include "render/scene.hpp"
#include "render/scene_painter.hpp"

namespace {

using namespace hexpen;

// At least `triangles` triangles: copies of the tessellated two-hole block (10.7k triangles
// each) side by side in rows of four. Made once per size (Google Benchmark runs each
// benchmark several times).
struct Blocks {
  core::TriangleMesh mesh;
  Eigen::Vector3d lo{0, 0, 0}, hi{0, 0, 0};
};
const Blocks& blocks_with(std::size_t triangles) {
  static std::map<std::size_t, Blocks> made;
  auto& b = made[triangles];
  if (!b.mesh.triangles.empty()) return b;
  const core::TriangleMesh one = core::tessellate(core::make_two_hole_block());
  for (int copy = 0; b.mesh.triangles.size() < triangles; ++copy) {
    const float dx = 110.0f * float(copy % 4), dy = 70.0f * float(copy / 4);
    const auto base = std::uint32_t(b.mesh.positions.size());
    for (auto p : one.positions) b.mesh.positions.push_back({p[0] + dx, p[1] + dy, p[2]});
    b.mesh.normals.insert(b.mesh.normals.end(), one.normals.begin(), one.normals.end());
    for (auto t : one.triangles) b.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    b.mesh.triangle_surface.insert(b.mesh.triangle_surface.end(), one.triangle_surface.begin(), one.triangle_surface.end());
    for (auto c : one.curves) {
      for (auto& p : c.points) p[0] += dx, p[1] += dy;
      b.mesh.curves.push_back(std::move(c));
    }
    b.hi = b.hi.cwiseMax(Eigen::Vector3d(100 + dx, 60 + dy, 40));
  }
  return b;
}

// What both frames draw: the blocks' scene seen from the iso view, and a 200-point pen stroke
// across the window with its pressure rising.
struct Frame {
  static constexpr int w = 1200, h = 900;
  const Blocks& blocks;
  render::ScenePainter painter;
  render::FlatPainter flat;
  pen::Camera camera;
  std::vector<render::InkPoint> ink;
  std::vector<render::FlatVertex> overlay;
  explicit Frame(const Blocks& b)
      : blocks(b), painter(render::model_scene(b.mesh)), camera(pen::framed_view("iso", b.lo, b.hi, double(w) / h)) {
    for (int i = 0; i < 200; ++i) ink.push_back({float(300 + 3 * i), float(450 + 100 * std::sin(i / 20.0)), float(i) / 200});
  }
  void draw_ink() {
    overlay.clear();
    render::append_ink_ribbon(ink, {}, overlay);
    flat.draw(overlay, w, h);
    render::finish_frame();
  }
  void report(benchmark::State& state) const {
    state.counters["triangles"] = double(blocks.mesh.triangles.size());
    state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  }
};

render::GlContext& context() {
  static render::GlContext context(64, 64, /*visible=*/false);  // one for the whole run
  return context;
}

void BM_ViewerFrame(benchmark::State& state) {
  context();
  render::OffscreenTarget window(Frame::w, Frame::h);
  Frame frame(blocks_with(std::size_t(state.range(0))));
  for (auto _ : state) {
    render::clear_for_scene();
    frame.painter.draw(frame.camera);
    frame.draw_ink();
  }
  frame.report(state);
}
BENCHMARK(BM_ViewerFrame)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

// A frame while the pen draws and the view stands still, as the viewer does it: the model drawn
// once into its own image, then per frame that image copied to the window and the ink on top.
void BM_InkFrameOverTheDrawnModel(benchmark::State& state) {
  context();
  render::OffscreenTarget window(Frame::w, Frame::h), model_image(Frame::w, Frame::h);
  Frame frame(blocks_with(std::size_t(state.range(0))));
  model_image.bind();
  render::clear_for_scene();
  frame.painter.draw(frame.camera);
  for (auto _ : state) {
    model_image.copy_to(&window);
    frame.draw_ink();
  }
  frame.report(state);
}
BENCHMARK(BM_InkFrameOverTheDrawnModel)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
