# render: GLFW/OpenGL 3.3 drawing of the model, visual aids, ink and meshes; offscreen snapshots.
hexpen_library(hexpen_render
  SOURCES
  image.cpp
  gl_context.cpp
  shader_program.cpp
  surface_painter.cpp
  line_painter.cpp
  flat_painter.cpp
  ink.cpp
  scene.cpp
  scene_painter.cpp
  hud.cpp
  viewer.cpp
  snapshot.cpp
  PUBLIC hexpen_pen hexpen_core Eigen3::Eigen
  PRIVATE PkgConfig::IMGUI glfw PkgConfig::EPOXY PkgConfig::STB
)
