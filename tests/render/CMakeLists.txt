set_property(DIRECTORY APPEND PROPERTY LABELS render)
hexpen_test(test_render_camera
  SOURCES camera_test.cpp draw_on_model_test.cpp
  LIBS hexpen_render
  LABEL sanitize)
hexpen_test(test_render_gl
  SOURCES snapshot_test.cpp
  LIBS hexpen_render
  LABEL gl)
