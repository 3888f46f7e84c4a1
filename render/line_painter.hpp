#pragma once
// Draws 3D polylines (curves, arrows, strokes, sheet outlines) a hair in front of the surfaces
// they lie on, so edges stay visible on the faces they bound.
#include <memory>
#include <vector>

#include "pen/camera.hpp"
#include "render/scene.hpp"

namespace hexpen::render {

class ShaderProgram;

class LinePainter {
 public:
  // Needs a current GL context.
  explicit LinePainter(const std::vector<SceneLine>& lines);
  ~LinePainter();
  LinePainter(const LinePainter&) = delete;
  LinePainter& operator=(const LinePainter&) = delete;

  void draw(const pen::Camera& camera) const;

 private:
  std::unique_ptr<ShaderProgram> program_;
  unsigned vao_ = 0, vbo_ = 0;
  int vertex_count_ = 0;  // GL_LINES: two per segment
};

}  // namespace hexpen::render
