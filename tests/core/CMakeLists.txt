set_property(DIRECTORY APPEND PROPERTY LABELS core)
hexpen_test(test_core
  SOURCES two_hole_block_test.cpp cad_io_test.cpp tessellate_test.cpp command_test.cpp
          session_test.cpp cad_parts_test.cpp cutting_tools_test.cpp
          smart_cut_test.cpp hex_quality_test.cpp sweep_mesher_test.cpp snap_line_test.cpp snap_circle_test.cpp snap_spline_test.cpp
          quad_smoothing_test.cpp hex_smoothing_test.cpp quad_corners_test.cpp quad_swaps_test.cpp face_outline_test.cpp quad_mesher_test.cpp interval_assignment_test.cpp submap_test.cpp ring_mesh_test.cpp disk_mesh_test.cpp tri_primitive_test.cpp level_pieces_test.cpp face_normal_test.cpp affine_fit_test.cpp spread_subset_test.cpp on_threads_test.cpp point_inside_face_test.cpp distance_to_surface_test.cpp without_instances_test.cpp edge_tolerance_band_test.cpp
          medial_object_test.cpp medial_voronoi_test.cpp medial_grouping_test.cpp medial_database_test.cpp cut_suggestions_test.cpp
  LIBS hexpen_core hexpen_occt Eigen3::Eigen ${EXODUS_LIBRARY}
  LABEL sanitize)
