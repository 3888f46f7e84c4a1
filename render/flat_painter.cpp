#include "render/flat_painter.hpp"

#include <epoxy/gl.h>

#include "render/shader_program.hpp"

namespace hexpen::render {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 pixel;
layout(location = 1) in vec4 colour;
uniform vec2 window;
out vec4 v_colour;
void main() {
  v_colour = colour;
  gl_Position = vec4(2.0 * pixel.x / window.x - 1.0, 1.0 - 2.0 * pixel.y / window.y, 0.0, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec4 v_colour;
out vec4 frag;
void main() { frag = v_colour; }
)";

}  // namespace

FlatPainter::FlatPainter() : program_(std::make_unique<ShaderProgram>(kVertexShader, kFragmentShader)) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(FlatVertex), reinterpret_cast<void*>(offsetof(FlatVertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(FlatVertex), reinterpret_cast<void*>(offsetof(FlatVertex, rgba)));
  glBindVertexArray(0);
}

FlatPainter::~FlatPainter() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void FlatPainter::draw(const std::vector<FlatVertex>& triangles, int width, int height) {
  if (triangles.empty()) return;
  glUseProgram(program_->id());
  glUniform2f(program_->uniform("window"), float(width), float(height));
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, triangles.size() * sizeof(FlatVertex), triangles.data(), GL_STREAM_DRAW);
  const GLboolean depth = glIsEnabled(GL_DEPTH_TEST);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<int>(triangles.size()));
  glDisable(GL_BLEND);
  if (depth) glEnable(GL_DEPTH_TEST);
  glBindVertexArray(0);
}

}  // namespace hexpen::render
