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
