# Tests sit in tests/<area>/, one file per behaviour. Each area's folder labels its tests with
# the area's name (input, gestures, core, render, app); each test binary adds one label of:
#   sanitize  meaningful under ASan/UBSan: `scripts/test --sanitize` runs these
#   gl        needs an OpenGL context: scripts/test runs ctest under xvfb-run when no display
#   cli       runs the real hexpen binary
# Tests that read ../shared/data skip with a message when it is absent.
include(GoogleTest)


function(hexpen_test name)
  # LOCK: a resource its tests use alone (ctest -j runs no two holders at once).
  cmake_parse_arguments(T "" "LABEL;LOCK" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_compile_options(${name} PRIVATE ${HEXPEN_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HEXPEN_SHARED_DATA="${HEXPEN_SHARED_DATA}"
    HEXPEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HEXPEN_BINARY="$<TARGET_FILE:hexpen>")
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  set(lock)
  if(T_LOCK)
    set(lock RESOURCE_LOCK ${T_LOCK})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} ${lock} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(input)
add_subdirectory(gestures)
add_subdirectory(core)
add_subdirectory(pen)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(udev)
add_subdirectory(fuzz)
