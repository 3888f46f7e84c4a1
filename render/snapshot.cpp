#include "render/snapshot.hpp"

#include <epoxy/gl.h>

#include "core/pick.hpp"
#include "core/sweep_mesher.hpp"
#include "core/tessellate.hpp"
#include "pen/camera.hpp"
#include "render/gl_context.hpp"
#include "render/surface_painter.hpp"

namespace hexpen::render {

Image snapshot(const core::Model& model, const SnapshotOptions& options) {
  const int w = options.width, h = options.height;
  if (w <= 0 || h <= 0 || w > 8192 || h > 8192)
    throw RenderError("snapshot size " + std::to_string(w) + "x" + std::to_string(h) +
                      " is outside 1..8192");
  core::TriangleMesh mesh = core::tessellate(model);
  auto summary = model.summary();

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
  glClearColor(0.97f, 0.97f, 0.98f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);

  pen::Camera camera;
  camera.aspect = double(w) / h;
  camera.yaw_deg = options.yaw_deg;
  camera.pitch_deg = options.pitch_deg;
  if (!model.empty())
    camera.fit({summary.bbox[0], summary.bbox[1], summary.bbox[2]},
               {summary.bbox[3], summary.bbox[4], summary.bbox[5]});
  {
    SurfacePainter painter(mesh, options.surface_colours);
    painter.draw(camera);
  }
  glFinish();

  Image image{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  std::vector<std::uint8_t> bottom_up(image.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  for (int y = 0; y < h; ++y)  // GL rows start at the bottom
    std::copy_n(&bottom_up[std::size_t(h - 1 - y) * w * 4], w * 4, &image.rgba[std::size_t(y) * w * 4]);

  glDeleteRenderbuffers(1, &depth);
  glDeleteRenderbuffers(1, &colour);
  glDeleteFramebuffers(1, &fbo);
  return image;
}

std::map<int, std::array<float, 3>> sweep_region_colours(const core::Model& model) {
  constexpr std::array<float, 3> kSource{0.25f, 0.45f, 0.9f}, kTarget{0.9f, 0.3f, 0.25f}, kLinking{0.35f, 0.75f, 0.4f},
      kNotSweepable{0.6f, 0.6f, 0.6f};
  std::map<int, std::array<float, 3>> colours;
  for (int id : model.volume_ids()) {
    const auto verdict = core::sweep_verdict(model, id);
    for (int surface : core::surfaces_of_volume(model, id)) {
      auto& c = colours[surface];
      if (!verdict.sweepable) c = kNotSweepable;
      else if (surface == verdict.source_surface) c = kSource;
      else if (surface == verdict.target_surface) c = kTarget;
      else c = kLinking;
    }
  }
  return colours;
}

}  // namespace hexpen::render
