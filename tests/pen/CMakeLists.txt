set_property(DIRECTORY APPEND PROPERTY LABELS pen)
hexpen_test(test_pen
  SOURCES camera_test.cpp draw_on_model_test.cpp pen_session_test.cpp pointer_strokes_test.cpp pick_entity_test.cpp
  LIBS hexpen_pen hexpen_input
  LABEL sanitize)
