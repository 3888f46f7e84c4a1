#pragma once
// Draws the model's triangulated surfaces, each surface in its own colour, lit from the eye.
#include <array>
#include <map>
#include <memory>
#include <vector>

#include "core/triangle_mesh.hpp"
#include "pen/camera.hpp"

namespace hexpen::render {

class ShaderProgram;

// The colour of surface `id` (1-based): a fixed palette so a surface keeps its colour.
std::array<float, 3> surface_colour(int id);

class SurfacePainter {
 public:
  // Needs a current GL context. `colours` overrides the palette for the surfaces it names.
  explicit SurfacePainter(const core::TriangleMesh& mesh, const std::map<int, std::array<float, 3>>& colours = {});
  ~SurfacePainter();
  SurfacePainter(const SurfacePainter&) = delete;
  SurfacePainter& operator=(const SurfacePainter&) = delete;

  void draw(const pen::Camera& camera) const;

 private:
  std::unique_ptr<ShaderProgram> program_;
  unsigned vao_ = 0, vbo_ = 0;
  int vertex_count_ = 0;
};

}  // namespace hexpen::render
