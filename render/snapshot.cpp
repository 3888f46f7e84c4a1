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
  Scene scene = model_scene(core::tessellate(model), options.surface_colours);
  if (options.arrows) add_sweep_arrows(model, scene);
  return snapshot(scene, {}, options);
}

Image snapshot(const Scene& scene, const std::vector<FlatVertex>& overlay, const SnapshotOptions& options) {
  const int w = options.width, h = options.height;
  if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
    throw RenderError("snapshot size " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1..16384");

  GlContext context(64, 64, /*visible=*/false);
  // Draw into our own framebuffer: a hidden window's default one may have no pixels.
  GLuint fbo = 0, colour = 0, depth = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("offscreen framebuffer is incomplete");

  glViewport(0, 0, w, h);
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
  Image image = read_framebuffer(w, h);
  glDeleteRenderbuffers(1, &depth);
  glDeleteRenderbuffers(1, &colour);
  glDeleteFramebuffers(1, &fbo);
  return image;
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
