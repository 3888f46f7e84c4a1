#include "render/line_painter.hpp"

#include <epoxy/gl.h>

#include "render/shader_program.hpp"

namespace hexpen::render {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 colour;
uniform mat4 view;
uniform mat4 projection;
out vec3 v_colour;
void main() {
  v_colour = colour;
  gl_Position = projection * view * vec4(position, 1.0);
  gl_Position.z -= 0.0004 * gl_Position.w;  // in front of the faces the line lies on
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_colour;
out vec4 frag;
void main() { frag = vec4(v_colour, 1.0); }
)";

struct Vertex {
  float position[3], colour[3];
};

}  // namespace

LinePainter::LinePainter(const std::vector<SceneLine>& lines)
    : program_(std::make_unique<ShaderProgram>(kVertexShader, kFragmentShader)) {
  std::vector<Vertex> vertices;
  for (const auto& line : lines)
    for (std::size_t i = 1; i < line.points.size(); ++i)
      for (const auto& p : {line.points[i - 1], line.points[i]})
        vertices.push_back({{p[0], p[1], p[2]}, {line.colour[0], line.colour[1], line.colour[2]}});
  vertex_count_ = static_cast<int>(vertices.size());
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(Vertex), vertices.data(), GL_STATIC_DRAW);
  for (int attr = 0; attr < 2; ++attr) {
    glEnableVertexAttribArray(attr);
    glVertexAttribPointer(attr, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(attr * 3 * sizeof(float)));
  }
  glBindVertexArray(0);
}

LinePainter::~LinePainter() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void LinePainter::draw(const pen::Camera& camera) const {
  if (vertex_count_ == 0) return;
  program_->use(camera);
  glBindVertexArray(vao_);
  glDrawArrays(GL_LINES, 0, vertex_count_);
  glBindVertexArray(0);
}

}  // namespace hexpen::render
