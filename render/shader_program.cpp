#include "render/shader_program.hpp"

#include <epoxy/gl.h>

#include "render/gl_context.hpp"

namespace hexpen::render {
namespace {

GLuint compile(GLenum kind, const std::string& source) {
  GLuint shader = glCreateShader(kind);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw RenderError(std::string(kind == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                      " shader does not compile: " + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertex_source, const std::string& fragment_source) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
  GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    throw RenderError(std::string("shader program does not link: ") + log);
  }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(id_); }

int ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

void ShaderProgram::use(const pen::Camera& camera) const {
  glUseProgram(id_);
  const Eigen::Matrix4f view = camera.view().cast<float>();
  const Eigen::Matrix4f projection = camera.projection().cast<float>();
  // Eigen is column-major, as GL expects.
  glUniformMatrix4fv(uniform("view"), 1, GL_FALSE, view.data());
  glUniformMatrix4fv(uniform("projection"), 1, GL_FALSE, projection.data());
}

}  // namespace hexpen::render
