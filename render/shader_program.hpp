#pragma once
#include <string>

namespace hexpen::render {

// A linked GLSL program; throws RenderError with the compiler's log when it does not build.
class ShaderProgram {
 public:
  ShaderProgram(const std::string& vertex_source, const std::string& fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;
  unsigned id() const { return id_; }
  int uniform(const char* name) const;

 private:
  unsigned id_ = 0;
};

}  // namespace hexpen::render
