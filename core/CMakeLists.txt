# core: the solid and everything done to it (B-rep, medial object, cuts, journal, mesh).
# OpenCASCADE and CGAL stay inside core's .cpp files and private *_impl.hpp headers.
hexpen_library(hexpen_core
  SOURCES
  model.cpp
  entity_ids.cpp
  unmerged_overlaps.cpp
  solid_volume.cpp
  volume_check.cpp
  cad_io.cpp
  two_hole_block.cpp
  tessellate.cpp
  ray_cast.cpp
  webcut.cpp
  cutting_tools.cpp
  imprint_merge.cpp
  command.cpp
  session.cpp
  pick.cpp
  smart_cut.cpp
  snap_line.cpp
  medial_voronoi.cpp
  medial_object.cpp
  medial_grouping.cpp
  medial_database.cpp
  cut_suggestions.cpp
  medial_export.cpp
  hex_quality.cpp
  quad_mesher.cpp
  gmsh_runtime.cpp
  mesh_import.cpp
  quad_smoothing.cpp
  sweep_mesher.cpp
  mesh_export.cpp
  PRIVATE hexpen_occt CGAL::CGAL Eigen3::Eigen ${GMSH_LIBRARY} ${EXODUS_LIBRARY}
)
