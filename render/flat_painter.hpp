#pragma once
// Draws 2D overlay triangles in window pixels over everything (ink, histogram bars), blended by
// their alpha. The triangles change every frame while the pen draws: draw() uploads them.
#include <memory>
#include <vector>

#include "render/ink.hpp"

namespace hexpen::render {

class ShaderProgram;

class FlatPainter {
 public:
  FlatPainter();  // needs a current GL context
  ~FlatPainter();
  FlatPainter(const FlatPainter&) = delete;
  FlatPainter& operator=(const FlatPainter&) = delete;

  void draw(const std::vector<FlatVertex>& triangles, int width, int height);

 private:
  std::unique_ptr<ShaderProgram> program_;
  unsigned vao_ = 0, vbo_ = 0;
};

}  // namespace hexpen::render
