# The fuzz targets (fuzz/targets.hpp). In a normal build they are a library that
# tests/fuzz/corpus_test.cpp runs over the seed corpus and crash regressions; configured with
# -DHEXPEN_FUZZ=ON and clang (scripts/fuzz) each also becomes a libFuzzer harness, fuzz_<name>.
set(HEXPEN_FUZZ_NAMES evemu libinput_record evtest hid_recorder hid_descriptor wacom_reports journal
    gesture_templates stroke_dataset expected_primitives)
set(sources targets/recordings.cpp targets/hid_reports.cpp targets/text_formats.cpp)
if(HEXPEN_FUZZ)
  # The journal parser without the rest of core (and so without OpenCASCADE).
  list(APPEND sources ${PROJECT_SOURCE_DIR}/core/command.cpp)
endif()
add_library(hexpen_fuzz_targets STATIC ${sources})
target_include_directories(hexpen_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(hexpen_fuzz_targets PRIVATE ${HEXPEN_WARNINGS})
target_link_libraries(hexpen_fuzz_targets PUBLIC hexpen_input hexpen_gestures)
if(NOT HEXPEN_FUZZ)
  target_link_libraries(hexpen_fuzz_targets PUBLIC hexpen_core)
  return()
endif()
foreach(name IN LISTS HEXPEN_FUZZ_NAMES)
  add_executable(fuzz_${name} libfuzzer_entry.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE HEXPEN_FUZZ_TARGET=${name})
  target_link_libraries(fuzz_${name} PRIVATE hexpen_fuzz_targets)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
