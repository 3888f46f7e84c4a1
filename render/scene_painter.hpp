#pragma once
// Draws a Scene (render/scene.hpp): its lit triangles, its lines, then its top lines over all. Built once per change of
// the scene; drawn every frame.
#include "pen/camera.hpp"
#include "render/line_painter.hpp"
#include "render/scene.hpp"
#include "render/surface_painter.hpp"

namespace hexpen::render {

class ScenePainter {
 public:
  explicit ScenePainter(const Scene& scene)  // needs a current GL context
      : surfaces_(scene.triangles, scene.triangle_colours), lines_(scene.lines), top_lines_(scene.top_lines) {}
  void draw(const pen::Camera& camera) const;

 private:
  SurfacePainter surfaces_;
  LinePainter lines_, top_lines_;
};

}  // namespace hexpen::render
