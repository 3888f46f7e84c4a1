set_property(DIRECTORY APPEND PROPERTY LABELS gestures)
hexpen_test(test_gestures
  SOURCES resample_test.cpp normalise_test.cpp stroke_dataset_test.cpp beautify_test.cpp
          recogniser_test.cpp
  LIBS hexpen_gestures Eigen3::Eigen
  LABEL sanitize)
