# Google Benchmark binaries (not tests; deliberately not registered with ctest). See
# docs/BENCHMARKS.md for how they are run and what the figures mean.
find_package(benchmark REQUIRED)

add_executable(stt_bench_core bench_core.cpp)
target_link_libraries(stt_bench_core PRIVATE stt_core stt_scenario benchmark::benchmark stt_warnings)
# The case studies' parameter sets are the core tests' (test_parameters.hpp).
target_include_directories(stt_bench_core PRIVATE ${PROJECT_SOURCE_DIR}/tests/common/core)
target_compile_definitions(stt_bench_core PRIVATE STT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(stt_bench_core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Raw Fast DDS ping-pong with the stack's message types and realtime QoS (deploy/bench_latency.sh).
if(TARGET stt_dds)
  add_executable(stt_dds_pingpong dds_pingpong.cpp)
  target_link_libraries(stt_dds_pingpong PRIVATE stt_dds stt_msgs stt_cli stt_warnings)
  target_compile_definitions(stt_dds_pingpong PRIVATE
    STT_DEFAULT_PROFILE="${PROJECT_SOURCE_DIR}/deploy/profiles/loopback.xml")
  set_target_properties(stt_dds_pingpong PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
