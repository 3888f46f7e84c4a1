#include "render/surface_painter.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdint>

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

SurfacePainter::SurfacePainter(const core::TriangleMesh& mesh, const std::vector<std::array<float, 3>>& triangle_colours)
    : program_(std::make_unique<ShaderProgram>(kVertexShader, kFragmentShader)) {
  // Indexed: each vertex is shaded once, not once per triangle around it (three to six times
  // fewer with Mesa's software rasteriser). A vertex takes its triangles' colour: vertices are
  // never shared across surfaces (or mesh faces), so the triangles around one agree.
  std::vector<Vertex> vertices(mesh.positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto& p = mesh.positions[i];
    const auto& n = mesh.normals[i];
    vertices[i] = {{p[0], p[1], p[2]}, {n[0], n[1], n[2]}, {0.7f, 0.7f, 0.7f}};
  }
  std::vector<std::uint32_t> indices;
  indices.reserve(mesh.triangles.size() * 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (auto index : mesh.triangles[t]) {
      if (t < triangle_colours.size()) std::copy_n(triangle_colours[t].begin(), 3, vertices[index].colour);
      indices.push_back(index);
    }
  index_count_ = static_cast<int>(indices.size());
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(Vertex), vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(std::uint32_t), indices.data(), GL_STATIC_DRAW);
  for (int attr = 0; attr < 3; ++attr) {
    glEnableVertexAttribArray(attr);
    glVertexAttribPointer(attr, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(attr * 3 * sizeof(float)));
  }
  glBindVertexArray(0);
}

SurfacePainter::~SurfacePainter() {
  glDeleteBuffers(1, &ebo_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void SurfacePainter::draw(const pen::Camera& camera) const {
  program_->use(camera);
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace hexpen::render
