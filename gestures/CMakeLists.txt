# gestures: 2D strokes -> recognised gestures and beautified primitives. Knows nothing of CAD.
hexpen_library(hexpen_gestures
  SOURCES
  path_length.cpp
  resample.cpp
  normalise.cpp
  stroke_dataset.cpp
  laplacian_smooth.cpp
  fit_line.cpp
  fit_circle.cpp
  fit_ellipse.cpp
  beautify.cpp
  expected_primitives.cpp
  recogniser.cpp
  recogniser_evaluation.cpp
  gesture_bindings.cpp
  stroke_role.cpp
  PRIVATE Eigen3::Eigen
)
