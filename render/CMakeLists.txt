# render: GLFW/OpenGL 3.3 drawing of the model, visual aids, ink and meshes; offscreen snapshots.
add_library(hexpen_render
  camera.cpp
  image.cpp
  gl_context.cpp
  shader_program.cpp
  surface_painter.cpp
  snapshot.cpp
)
target_include_directories(hexpen_render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(hexpen_render PRIVATE ${HEXPEN_WARNINGS})
target_link_libraries(hexpen_render
  PUBLIC hexpen_core Eigen3::Eigen
  PRIVATE glfw PkgConfig::EPOXY PkgConfig::STB)
