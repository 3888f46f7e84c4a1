set_property(DIRECTORY APPEND PROPERTY LABELS render)
hexpen_test(test_render_gl
  SOURCES snapshot_test.cpp
  LIBS hexpen_render
  LABEL gl)
hexpen_test(test_render_regions
  SOURCES sweep_regions_test.cpp
  LIBS hexpen_render
  LABEL sanitize)
hexpen_test(test_render_scene
  SOURCES scene_test.cpp
  LIBS hexpen_render
  LABEL sanitize)
