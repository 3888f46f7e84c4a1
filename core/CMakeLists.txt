# core: the solid and everything done to it (B-rep, medial object, cuts, journal, mesh).
# OpenCASCADE and CGAL stay inside core's .cpp files and private *_impl.hpp headers.
add_library(hexpen_core
  model.cpp
  two_hole_block.cpp
  step_io.cpp
  tessellate.cpp
)
target_include_directories(hexpen_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(hexpen_core PRIVATE ${HEXPEN_WARNINGS})
target_link_libraries(hexpen_core PRIVATE hexpen_occt)
