# Benchmarks (Google Benchmark). Speed targets are checked here, never in unit tests.
add_executable(bench_input bench_input.cpp)
target_compile_options(bench_input PRIVATE ${HEXPEN_WARNINGS})
target_link_libraries(bench_input PRIVATE hexpen_input benchmark::benchmark_main)
