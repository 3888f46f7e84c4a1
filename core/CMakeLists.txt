# core: the solid and everything done to it (B-rep, medial object, cuts, journal, mesh).
# OpenCASCADE and CGAL stay inside core's .cpp files and private *_impl.hpp headers.
add_library(hexpen_core
  model.cpp
  entity_ids.cpp
  unmerged_overlaps.cpp
  solid_volume.cpp
  volume_check.cpp
  cad_io.cpp
  two_hole_block.cpp
  tessellate.cpp
  webcut.cpp
  imprint_merge.cpp
  command.cpp
  session.cpp
)
target_include_directories(hexpen_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(hexpen_core PRIVATE ${HEXPEN_WARNINGS})
target_link_libraries(hexpen_core PRIVATE hexpen_occt)
