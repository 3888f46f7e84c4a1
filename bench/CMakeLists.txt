# Benchmarks (Google Benchmark). Speed targets are checked here, never in unit tests.
add_executable(bench_input bench_input.cpp)
target_compile_options(bench_input PRIVATE ${HEXPEN_WARNINGS})
target_include_directories(bench_input PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_input PRIVATE hexpen_input benchmark::benchmark_main)

add_executable(bench_core bench_core.cpp)
target_compile_options(bench_core PRIVATE ${HEXPEN_WARNINGS})
target_compile_definitions(bench_core PRIVATE HEXPEN_SHARED_DATA="${HEXPEN_SHARED_DATA}")
target_link_libraries(bench_core PRIVATE hexpen_core hexpen_occt benchmark::benchmark_main)

add_executable(bench_gestures bench_gestures.cpp)
target_compile_options(bench_gestures PRIVATE ${HEXPEN_WARNINGS})
target_include_directories(bench_gestures PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_gestures PRIVATE HEXPEN_SHARED_DATA="${HEXPEN_SHARED_DATA}"
  HEXPEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_gestures PRIVATE hexpen_gestures benchmark::benchmark_main)

add_executable(bench_mesh bench_mesh.cpp)
target_compile_options(bench_mesh PRIVATE ${HEXPEN_WARNINGS})
target_link_libraries(bench_mesh PRIVATE hexpen_core benchmark::benchmark_main)

add_executable(bench_render bench_render.cpp)
target_compile_options(bench_render PRIVATE ${HEXPEN_WARNINGS})
target_link_libraries(bench_render PRIVATE hexpen_render benchmark::benchmark_main)

add_executable(bench_snap bench_snap.cpp)
target_compile_options(bench_snap PRIVATE ${HEXPEN_WARNINGS})
target_include_directories(bench_snap PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_snap PRIVATE hexpen_core hexpen_gestures benchmark::benchmark_main)

# An independent reader of the meshes hexpen writes (Gmsh alone, no hexpen code): bench/mesh_quality
# checks every case's .msh with it.
add_executable(msh_check msh_check.cpp)
target_compile_options(msh_check PRIVATE ${HEXPEN_WARNINGS})
target_include_directories(msh_check SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(msh_check PRIVATE ${GMSH_LIBRARY})

# The quality figures double as a test: every case meshes, and msh_check reads back what hexpen
# reported (skipped without ../shared).
add_test(NAME MeshQuality.EveryCaseMeshesAndReadsBackTheSame
         COMMAND ${PROJECT_SOURCE_DIR}/bench/mesh_quality ${CMAKE_BINARY_DIR})
set_tests_properties(MeshQuality.EveryCaseMeshesAndReadsBackTheSame PROPERTIES
  LABELS "cli" SKIP_REGULAR_EXPRESSION "skipped, no shared data"
  ENVIRONMENT "HEXPEN_SHARED_DATA=${HEXPEN_SHARED_DATA}")

# So do the random cuts (bench/random_cuts BUILD SEED TRIALS AT_LEAST MOST_CUTS MODEL): each test
# fails when fewer than AT_LEAST of the journals hexpen accepts mesh conformally with no hex
# under 0.5.
function(add_random_cuts_test name seed trials at_least most_cuts model)
  add_test(NAME RandomCuts.${name}
           COMMAND ${PROJECT_SOURCE_DIR}/bench/random_cuts ${CMAKE_BINARY_DIR} ${seed} ${trials} ${at_least} ${most_cuts} ${model})
  set_tests_properties(RandomCuts.${name} PROPERTIES LABELS "cli" SKIP_REGULAR_EXPRESSION "skipped, no shared data")
endfunction()
# The brick: of seed 1's 110 journals hexpen accepts, all pass (105 on 2026-12-18 before carried
# nodes); 109 required.
add_random_cuts_test(MostDecompositionsOfABrickMeshConformally 1 150 109 4 brick)
# The demo's two-hole block, cut between its holes and up to four times more: all 66 of seed 1's
# 100 that hexpen accepts (since 2026-12-18, after two fixes to the order volumes are meshed in;
# every session since).
add_random_cuts_test(MostDecompositionsOfTheTwoHoleBlockMeshConformally 1 100 66 5 block)
# The brick cut upright at 45 degree steps and across: all 71 of seed 1's (2026-12-25, since the
# quad edge swaps; 70 from 2026-12-18, 68 before that).
add_random_cuts_test(MostSlantedDecompositionsOfABrickMeshConformally 1 100 71 4 slanted)
# With up to seven cuts, about 20 s each: the slanted brick's seed 3, all 59 (2026-12-25: trial 70
# was 0.420 before a face's one poor mesh got other candidates), and the two-hole block's seed 15
# at 80 trials, all 36 (trial 35 was 0.129 before the layers' shares came from the outline's nodes).
add_random_cuts_test(SlantedDecompositionsWithUpToSevenCutsMeshConformally 3 150 59 7 slanted)
add_random_cuts_test(TwoHoleBlockDecompositionsWithUpToSevenCutsMeshConformally 15 80 36 7 block)
# ../shared's STEP rod, its tolerances a real CAD file's (skipped without ../shared): of seed 1's
# 25 journals and seed 2's 28, all pass; seed 1 held three failures before nodes merged within
# the CAD's tolerance (two nonconformal, one with a volume not meshed), seed 2 one (320 open edges)
# before a source edge kept the nodes placed on it within its vertices' tolerance.
add_random_cuts_test(DecompositionsOfTheSharedStepRodMeshConformally 1 40 25 4 ${HEXPEN_SHARED_DATA}/cad/occt/bug3883_xr2-ct-214_rod.stp)
add_random_cuts_test(MoreDecompositionsOfTheSharedStepRodMeshConformally 2 40 28 4 ${HEXPEN_SHARED_DATA}/cad/occt/bug3883_xr2-ct-214_rod.stp)
