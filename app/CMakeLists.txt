# app: the `hexpen` executable. Parses arguments and wires the layers; no logic of its own.
add_executable(hexpen
  main.cpp
  demo_command.cpp
  run_command.cpp
  replay_command.cpp
  devices_command.cpp
  strokes_command.cpp
  gestures_command.cpp
  pen_strokes.cpp
  mesh_command.cpp
  session_command.cpp
  analyze_command.cpp
  snapshot_command.cpp
  view_command.cpp
)
target_compile_definitions(hexpen PRIVATE HEXPEN_VERSION="${PROJECT_VERSION}"
  HEXPEN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_compile_options(hexpen PRIVATE ${HEXPEN_WARNINGS})
target_link_libraries(hexpen PRIVATE
  hexpen_input hexpen_gestures hexpen_core hexpen_pen hexpen_render
  CLI11::CLI11 nlohmann_json::nlohmann_json)
