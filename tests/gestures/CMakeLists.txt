set_property(DIRECTORY APPEND PROPERTY LABELS gestures)
hexpen_test(test_gestures
  SOURCES resample_test.cpp normalise_test.cpp stroke_dataset_test.cpp beautify_test.cpp expected_primitives_test.cpp
          recogniser_test.cpp gesture_bindings_test.cpp
  LIBS hexpen_gestures Eigen3::Eigen
  LABEL sanitize)
# Across layers: the virtual pen's captures through the input layer into the recogniser.
hexpen_test(test_builtin_gestures
  SOURCES builtin_gestures_test.cpp primitive_captures_test.cpp
  LIBS hexpen_gestures hexpen_input hexpen_pen
  LABEL sanitize)
