#include "render/scene_painter.hpp"

#include <epoxy/gl.h>

namespace hexpen::render {

void ScenePainter::draw(const pen::Camera& camera) const {
  surfaces_.draw(camera);
  lines_.draw(camera);
  const GLboolean depth = glIsEnabled(GL_DEPTH_TEST);
  glDisable(GL_DEPTH_TEST);
  top_lines_.draw(camera);
  if (depth) glEnable(GL_DEPTH_TEST);
}

}  // namespace hexpen::render
