set_property(DIRECTORY APPEND PROPERTY LABELS render)
hexpen_test(test_render_gl
  SOURCES snapshot_test.cpp
  LIBS hexpen_render
  LABEL gl)
