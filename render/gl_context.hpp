#pragma once
// An OpenGL 3.3 core context from GLFW. Hidden for offscreen work (snapshots, tests under
// xvfb-run with Mesa's llvmpipe), visible for the viewer.
#include <string>

#include "render/image.hpp"
#include "render/render_error.hpp"

struct GLFWwindow;

namespace hexpen::render {

class GlContext {
 public:
  GlContext(int width, int height, bool visible, const std::string& title = "hexpen");
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  GLFWwindow* window() const { return window_; }
  std::string renderer_name() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  GLFWwindow* window_ = nullptr;
};

// A framebuffer object of its own (colour and depth) to draw into offscreen: a hidden window's
// default framebuffer may have no pixels. Bound while it lives; needs a current context.
class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height);  // throws RenderError when incomplete
  ~OffscreenTarget();
  int width() const { return width_; }
  int height() const { return height_; }
  void bind() const;  // draw into it again
  // Copies its pixels onto `target` (null: the window's framebuffer), which is then bound.
  void copy_to(const OffscreenTarget* target = nullptr) const;
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

 private:
  void release();
  unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

// Clears colour and depth to the background every view uses, with depth testing on.
void clear_for_scene();

// Waits until everything drawn so far is done (glFinish): frame-time measurements.
void finish_frame();

// The bound framebuffer's pixels, rows top to bottom (GL's start at the bottom).
Image read_framebuffer(int width, int height);

}  // namespace hexpen::render
