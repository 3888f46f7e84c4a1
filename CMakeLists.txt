cmake_minimum_required(VERSION 3.25)
project(hexpen VERSION 0.1.0 LANGUAGES C CXX)

# hexpen: decompose a CAD solid into hex-meshable pieces by drawing on it.
# Layers (dependency direction is top to bottom, never back up):
#   input     tablet devices and recordings -> PenSample, Stroke   (no geometry)
#   gestures  2D strokes -> Gesture or Primitive2D                 (no CAD)
#   core      the solid: model, medial object, cuts, journal, mesh (OpenCASCADE, CGAL, Eigen)
#   render    GLFW/OpenGL viewer and offscreen snapshots           (may use all three)
#   app       the `hexpen` executable: argument parsing and wiring only

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXPEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXPEN_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(HEXPEN_FUZZ "Build only the libFuzzer harnesses of fuzz/ (needs clang; see scripts/fuzz)" OFF)
set(HEXPEN_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Third-party test data; tests and benchmarks that need it skip when it is absent")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(HEXPEN_FUZZ)
  # Coverage for libFuzzer and the sanitizers in every library the harnesses reach.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

if(HEXPEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for our own code only; third-party headers come in as SYSTEM.
# -Wno-restrict: GCC 12's false positive on std::string concatenation inlined from CLI11's
# formatter (GCC bug 105329), not a finding about our code.
set(HEXPEN_WARNINGS -Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND HEXPEN_WARNINGS -Wno-restrict)
endif()

# --- Dependencies: Debian bookworm packages only (scripts/packages.txt lists them) ---
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEVDEV REQUIRED IMPORTED_TARGET libevdev)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(LIBWACOM REQUIRED IMPORTED_TARGET libwacom)
pkg_check_modules(LIBUDEV REQUIRED IMPORTED_TARGET libudev)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED CONFIG)
# TBB lets CGAL build the medial object's Delaunay triangulation on every core.
find_package(TBB REQUIRED CONFIG)
include(CGAL_TBB_support)
# Gmsh (quad meshing of source faces) and Exodus II (mesh export) ship no CMake config in Debian.
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
# core opens Gmsh when it first needs it (core/gmsh_runtime.hpp), by its soname; tests that read
# meshes back with Gmsh link it.
execute_process(COMMAND objdump -p "${GMSH_LIBRARY}" OUTPUT_VARIABLE GMSH_DYNAMIC_SECTION ERROR_QUIET)
if(GMSH_DYNAMIC_SECTION MATCHES "SONAME +([^\n ]+)")
  set(GMSH_SONAME "${CMAKE_MATCH_1}")
else()
  file(REAL_PATH "${GMSH_LIBRARY}" GMSH_SONAME)
endif()
find_library(EXODUS_LIBRARY exoIIv2c REQUIRED)
# GLPK solves the interval assignment as an integer program (core/interval_assignment.cpp).
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_path(EXODUS_INCLUDE_DIR exodusII.h REQUIRED)
find_package(OpenCASCADE REQUIRED CONFIG)
find_package(glfw3 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(Threads REQUIRED)

# One library per layer: sources, the repository root as include path, our warnings.
function(hexpen_library name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${L_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${HEXPEN_WARNINGS})
  target_link_libraries(${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
endfunction()

# OpenCASCADE's config gives bare target names; collect the ones core links in one place.
add_library(hexpen_occt INTERFACE)
target_include_directories(hexpen_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(hexpen_occt INTERFACE
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO
  TKShHealing TKBool TKOffset TKMesh TKXSBase TKSTEP TKSTEPBase TKIGES TKXDESTEP)

add_subdirectory(input)
add_subdirectory(gestures)
if(HEXPEN_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(core)
add_subdirectory(pen)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(fuzz)

enable_testing()
find_package(GTest REQUIRED CONFIG)
# bench/ first: tests/app checks bench/msh_check, the independent mesh reader, when it is built.
if(HEXPEN_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
  add_subdirectory(bench)
endif()
add_subdirectory(tests)
