#pragma once
// Draws lit triangles, each in its own colour, lit from the eye: the model's surfaces or a mesh's faces.
#include <array>
#include <memory>
#include <vector>

#include "core/triangle_mesh.hpp"
#include "pen/camera.hpp"

namespace hexpen::render {

class ShaderProgram;

class SurfacePainter {
 public:
  // Needs a current GL context. One colour per triangle.
  SurfacePainter(const core::TriangleMesh& mesh, const std::vector<std::array<float, 3>>& triangle_colours);
  ~SurfacePainter();
  SurfacePainter(const SurfacePainter&) = delete;
  SurfacePainter& operator=(const SurfacePainter&) = delete;

  void draw(const pen::Camera& camera) const;

 private:
  std::unique_ptr<ShaderProgram> program_;
  unsigned vao_ = 0, vbo_ = 0, ebo_ = 0;
  int index_count_ = 0;
};

}  // namespace hexpen::render
