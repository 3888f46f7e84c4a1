# pen: the pen session, headless — strokes in screen pixels in, commands out (gesture or
# geometry, binding, projection through the camera onto the model, command). `hexpen session`
# and the viewer run this same code; render only shows its state.
hexpen_library(hexpen_pen
  SOURCES
  camera.cpp
  pen_session.cpp
  pointer_strokes.cpp
  pick_entity.cpp
  PUBLIC hexpen_core hexpen_gestures hexpen_input Eigen3::Eigen
)
