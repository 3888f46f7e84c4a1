set_property(DIRECTORY APPEND PROPERTY LABELS app)
hexpen_test(test_cli
  SOURCES cli_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABEL cli)
add_dependencies(test_cli hexpen)
hexpen_test(test_crash_safety
  SOURCES crash_safety_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABEL cli)
add_dependencies(test_crash_safety hexpen)
# Visible windows on one X display: the mouse test's pointer and keys must reach its own window.
hexpen_test(test_viewer
  SOURCES viewer_test.cpp
  LIBS hexpen_render nlohmann_json::nlohmann_json
  LABEL cli
  LOCK x_display_input)
add_dependencies(test_viewer hexpen)
# bench/msh_check, the independent reader bench/mesh_quality relies on (built with the benchmarks).
if(TARGET msh_check)
  hexpen_test(test_msh_check
    SOURCES msh_check_test.cpp
    LIBS nlohmann_json::nlohmann_json
    LABEL cli)
  target_compile_definitions(test_msh_check PRIVATE HEXPEN_MSH_CHECK="$<TARGET_FILE:msh_check>")
  add_dependencies(test_msh_check hexpen msh_check)
endif()
