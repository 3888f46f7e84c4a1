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
  snap_index.cpp
  snap_circle.cpp
  snap_spline.cpp
  perforated_plate.cpp
  spread_subset.cpp
  medial_voronoi.cpp
  medial_object.cpp
  medial_grouping.cpp
  medial_database.cpp
  cut_suggestions.cpp
  medial_export.cpp
  hex_quality.cpp
  quad_mesher.cpp
  interval_assignment.cpp
  gmsh_runtime.cpp
  mesh_import.cpp
  quad_smoothing.cpp
  submap.cpp
  ring_mesh.cpp
  disk_mesh.cpp
  face_normal.cpp
  sweep_mesher.cpp
  affine_fit.cpp
  mesh_export.cpp
  PRIVATE hexpen_occt CGAL::CGAL CGAL::TBB_support Eigen3::Eigen ${EXODUS_LIBRARY} ${CMAKE_DL_LIBS}
)
set_source_files_properties(gmsh_runtime.cpp PROPERTIES COMPILE_DEFINITIONS "HEXPEN_GMSH_LIBRARY=\"${GMSH_SONAME}\"")
