#pragma once
#include <string>

#include "pen/camera.hpp"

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
  // Makes the program current with the camera's `view` and `projection` matrices set.
  void use(const pen::Camera& camera) const;

 private:
  unsigned id_ = 0;
};

}  // namespace hexpen::render
