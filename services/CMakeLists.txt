# services/ by role: tools/ (offline and user tools), lib/cli (their command-line helpers), and
# with Fast DDS lib/ (the DDS and bag libraries), stages/ (the stack's computing stages and the
# obstacle source), plants/ (the simulated plant, the plant bridges and the plant-contract check),
# recording/ (record, inspect, replay ROS 2 bags).
# Header-only command-line helpers of the tools (stt/cli_options.hpp).
add_library(stt_cli INTERFACE)
target_include_directories(stt_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/lib/cli/include)
target_link_libraries(stt_cli INTERFACE CLI11::CLI11)
add_subdirectory(tools/stt_check)
add_subdirectory(tools/stt_sim)
add_subdirectory(tools/stt_design)
add_subdirectory(tools/stt_campaign)
if(STT_BUILD_DDS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/dds_services.cmake)
endif()
