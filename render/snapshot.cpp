#include "render/snapshot.hpp"

#include <epoxy/gl.h>

#include <limits>

#include "core/tessellate.hpp"
#include "pen/camera.hpp"
#include "render/flat_painter.hpp"
#include "render/gl_context.hpp"
#include "render/scene_painter.hpp"

namespace hexpen::render {

Image snapshot(const core::Model& model, const SnapshotOptions& options) {
  return snapshot(model_scene(core::tessellate(model)), {}, options);
}

Image snapshot(const Scene& scene, const std::vector<FlatVertex>& overlay, const SnapshotOptions& options) {
  const int w = options.width, h = options.height;
  if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
    throw RenderError("snapshot size " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1..16384");

  GlContext context(64, 64, /*visible=*/false);
  OffscreenTarget target(w, h);
  clear_for_scene();

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const auto& p : scene.triangles.positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], double(p[k])), hi[k] = std::max(hi[k], double(p[k]));
  pen::Camera camera;
  camera.aspect = double(w) / h;
  camera.yaw_deg = options.yaw_deg;
  camera.pitch_deg = options.pitch_deg;
  if (!scene.triangles.positions.empty()) camera.fit(lo, hi);
  {
    ScenePainter painter(scene);
    painter.draw(camera);
    FlatPainter flat;
    flat.draw(overlay, w, h);
  }
  glFinish();
  return read_framebuffer(w, h);
}

Image mesh_snapshot(const core::HexMesh& mesh, const std::vector<double>& sj, const core::Model& model,
                    const SnapshotOptions& options) {
  std::vector<FlatVertex> histogram;
  append_quality_histogram(sj, 10, float(options.height - 90), 200, 80, histogram);
  Scene scene = mesh_scene(mesh, sj);
  for (auto& line : model_scene(core::tessellate(model)).lines) scene.lines.push_back(std::move(line));
  return snapshot(scene, histogram, options);
}

}  // namespace hexpen::render
