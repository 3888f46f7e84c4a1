#include "render/surface_painter.hpp"

#include <epoxy/gl.h>

#include <cmath>

#include "render/shader_program.hpp"

namespace hexpen::render {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 colour;
uniform mat4 view;
uniform mat4 projection;
out vec3 v_normal;
out vec3 v_colour;
void main() {
  v_normal = mat3(view) * normal;
  v_colour = colour;
  gl_Position = projection * view * vec4(position, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_normal;
in vec3 v_colour;
out vec4 frag;
void main() {
  // Headlight: light comes from the eye, so faces turned to the viewer are brightest.
  float lambert = abs(normalize(v_normal).z);
  frag = vec4(v_colour * (0.35 + 0.65 * lambert), 1.0);
}
)";

struct Vertex {
  float position[3], normal[3], colour[3];
};

}  // namespace

std::array<float, 3> surface_colour(int id) {
  // Golden-angle hues keep neighbouring ids apart; soft saturation for a CAD look.
  double hue = std::fmod(id * 137.508, 360.0) / 60.0;
  double x = 1 - std::abs(std::fmod(hue, 2.0) - 1);
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0: r = 1, g = x; break;
    case 1: r = x, g = 1; break;
    case 2: g = 1, b = x; break;
    case 3: g = x, b = 1; break;
    case 4: r = x, b = 1; break;
    default: r = 1, b = x; break;
  }
  auto soften = [](double c) { return float(0.35 + 0.55 * c); };
  return {soften(r), soften(g), soften(b)};
}

SurfacePainter::SurfacePainter(const core::TriangleMesh& mesh, const std::map<int, std::array<float, 3>>& colours)
    : program_(std::make_unique<ShaderProgram>(kVertexShader, kFragmentShader)) {
  std::vector<Vertex> vertices;
  vertices.reserve(mesh.triangles.size() * 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto own = colours.find(mesh.triangle_surface[t]);
    const auto colour = own != colours.end() ? own->second : surface_colour(mesh.triangle_surface[t]);
    for (auto index : mesh.triangles[t]) {
      const auto& p = mesh.positions[index];
      const auto& n = mesh.normals[index];
      vertices.push_back({{p[0], p[1], p[2]}, {n[0], n[1], n[2]}, {colour[0], colour[1], colour[2]}});
    }
  }
  vertex_count_ = static_cast<int>(vertices.size());
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(Vertex), vertices.data(), GL_STATIC_DRAW);
  for (int attr = 0; attr < 3; ++attr) {
    glEnableVertexAttribArray(attr);
    glVertexAttribPointer(attr, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(attr * 3 * sizeof(float)));
  }
  glBindVertexArray(0);
}

SurfacePainter::~SurfacePainter() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void SurfacePainter::draw(const pen::Camera& camera) const {
  glUseProgram(program_->id());
  Eigen::Matrix4f view = camera.view().cast<float>();
  Eigen::Matrix4f projection = camera.projection().cast<float>();
  // Eigen is column-major, as GL expects.
  glUniformMatrix4fv(program_->uniform("view"), 1, GL_FALSE, view.data());
  glUniformMatrix4fv(program_->uniform("projection"), 1, GL_FALSE, projection.data());
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, vertex_count_);
  glBindVertexArray(0);
}

}  // namespace hexpen::render
