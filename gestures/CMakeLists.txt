# gestures: 2D strokes -> recognised gestures and beautified primitives. Knows nothing of CAD.
add_library(hexpen_gestures
  path_length.cpp
  resample.cpp
  normalise.cpp
  stroke_dataset.cpp
)
target_include_directories(hexpen_gestures PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(hexpen_gestures PRIVATE ${HEXPEN_WARNINGS})
