# Fuzz targets (docs/FUZZING.md). Every target is one LLVMFuzzerTestOneInput source; each is built
#  - always as stt_fuzz_replay_<name> (replay_main.cpp: runs every committed seed and regression
#    input once; ctest stt_fuzz_replay_<name>), with any compiler, sanitized when STT_SANITIZE is on;
#  - with STT_FUZZ=ON (clang) also as fuzz_<name>, linked with libFuzzer, for deploy/run-tests.sh
#    to fuzz for a bounded time.
# Inputs: corpus/<name>/ (seeds), regressions/<name>/ (every crash found, kept as a test).
set(stt_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

# stt_add_fuzz_target(NAME SOURCES src... LIBS lib... SEEDS dir...)
function(stt_add_fuzz_target name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS;SEEDS" ${ARGN})
  set(inputs ${stt_fuzz_dir}/corpus/${name} ${arg_SEEDS})
  if(EXISTS ${stt_fuzz_dir}/regressions/${name})  # a target with findings
    list(APPEND inputs ${stt_fuzz_dir}/regressions/${name})
  endif()
  add_executable(stt_fuzz_replay_${name} ${arg_SOURCES} ${stt_fuzz_dir}/replay_main.cpp)
  target_link_libraries(stt_fuzz_replay_${name} PRIVATE ${arg_LIBS} stt_warnings)
  target_compile_definitions(stt_fuzz_replay_${name} PRIVATE STT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME stt_fuzz_replay_${name} COMMAND stt_fuzz_replay_${name} ${inputs})
  set_tests_properties(stt_fuzz_replay_${name} PROPERTIES TIMEOUT 120 LABELS fuzz_replay)
  set_property(GLOBAL APPEND PROPERTY STT_FUZZ_REPLAYS stt_fuzz_replay_${name})
  if(STT_FUZZ)
    add_executable(fuzz_${name} ${arg_SOURCES})
    target_link_libraries(fuzz_${name} PRIVATE ${arg_LIBS} stt_warnings)
    target_compile_definitions(fuzz_${name} PRIVATE STT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_property(GLOBAL APPEND PROPERTY STT_FUZZ_TARGETS fuzz_${name})
  endif()
endfunction()

stt_add_fuzz_target(scenario SOURCES fuzz_scenario.cpp LIBS stt_scenario
                    SEEDS ${PROJECT_SOURCE_DIR}/deploy/scenarios ${PROJECT_SOURCE_DIR}/tests/data/scenarios)

if(NOT STT_BUILD_DDS)
  stt_test_resources()
  return()
endif()

# The scenarios the message targets' core stages are built from (compiled once for all targets).
add_library(stt_fuzz_support STATIC harness_scenarios.cpp)
target_link_libraries(stt_fuzz_support PUBLIC stt_dds stt_stages PRIVATE stt_warnings)
target_compile_definitions(stt_fuzz_support PRIVATE STT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(name plant_state tube command obstacle_measurements obstacle_estimates sim_events health
             run_control odometry)
  stt_add_fuzz_target(${name} SOURCES fuzz_${name}.cpp LIBS stt_fuzz_support)
endforeach()

# The bag reader (stt-replay's and stt-bag's input): a .db3 file or an offered_qos_profiles text.
stt_add_fuzz_target(bag SOURCES fuzz_bag.cpp LIBS stt_bag)

# Writes the message and bag seed corpus (tests/fuzz/corpus/<name>/ is its committed output).
add_executable(stt_fuzz_make_seeds make_seeds.cpp)
target_link_libraries(stt_fuzz_make_seeds PRIVATE stt_dds stt_bag stt_warnings)  # stt_bag: SQLite too

# One target building every fuzz_<name> (STT_FUZZ=ON only); stt_fuzz_replays (tests/CMakeLists.txt)
# builds every replay.
get_property(stt_fuzz_targets GLOBAL PROPERTY STT_FUZZ_TARGETS)
if(stt_fuzz_targets)
  add_custom_target(stt_fuzz_all DEPENDS ${stt_fuzz_targets})
endif()
stt_test_resources()
