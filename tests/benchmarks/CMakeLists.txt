# Google Benchmark binaries (not tests; deliberately not registered with ctest). See
# docs/BENCHMARKS.md for how they are run and what the figures mean.
find_package(benchmark REQUIRED)

add_executable(stt_bench_core bench_core.cpp)
target_link_libraries(stt_bench_core PRIVATE stt_core stt_scenario benchmark::benchmark stt_warnings)
set_target_properties(stt_bench_core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
