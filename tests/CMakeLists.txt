find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find shipped scenarios and test data.
set(STT_SOURCE_DIR ${PROJECT_SOURCE_DIR})

function(stt_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main stt_warnings)
  target_compile_definitions(${name} PRIVATE STT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             STT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(common/core)
add_subdirectory(common/scenario)
add_subdirectory(common/plant)
add_subdirectory(common/sim)
add_subdirectory(idl)
add_subdirectory(services)
add_subdirectory(services/tools)
add_subdirectory(services/design)
add_subdirectory(services/campaign)
add_subdirectory(fuzz)
if(STT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
