find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find shipped scenarios and test data.
set(STT_SOURCE_DIR ${PROJECT_SOURCE_DIR})

function(stt_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main stt_warnings)
  target_compile_definitions(${name} PRIVATE STT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             STT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Label gtest: the GoogleTests start no DDS process; deploy/run-tests.sh runs them sanitized
  # (target stt_gtests builds them all).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gtest RESOURCE_GROUPS cpus:1)
  set_property(GLOBAL APPEND PROPERTY STT_GTEST_TARGETS ${name})
endfunction()

# Every test of the calling directory that declares no RESOURCE_GROUPS takes one of the "cpus"
# slots of tests/ctest_resources.json (deploy/run-tests.sh: 4 slots for the 2 cores; see
# tests/services/CMakeLists.txt, "Scheduling"). Called last in each tests/ CMakeLists.txt that
# adds tests with add_test; stt_add_test's GoogleTests declare theirs when discovered.
function(stt_test_resources)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    get_test_property(${test} RESOURCE_GROUPS groups)
    if(NOT groups)
      set_tests_properties(${test} PROPERTIES RESOURCE_GROUPS cpus:1)
    endif()
  endforeach()
endfunction()

add_subdirectory(common/core)
add_subdirectory(common/exit_codes)
add_subdirectory(common/scenario)
add_subdirectory(common/plant)
add_subdirectory(common/sim)
add_subdirectory(idl)
add_subdirectory(services)
add_subdirectory(services/tools)
add_subdirectory(services/design)
add_subdirectory(services/campaign)
add_subdirectory(fuzz)
# The sanitized subset of deploy/run-tests.sh: every GoogleTest (label gtest) and every fuzz
# replay (label fuzz_replay), built by these two targets without the rest of the tree.
get_property(stt_gtest_targets GLOBAL PROPERTY STT_GTEST_TARGETS)
add_custom_target(stt_gtests DEPENDS ${stt_gtest_targets})
get_property(stt_fuzz_replays GLOBAL PROPERTY STT_FUZZ_REPLAYS)
add_custom_target(stt_fuzz_replays DEPENDS ${stt_fuzz_replays})
if(STT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
