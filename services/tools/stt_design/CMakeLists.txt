# stt-design: NLopt search for the fastest design the sound certificate accepts (docs/DESIGN.md).
# Debian's libnlopt-cxx-dev brings nlopt.hpp (header-only C++ API) and depends on libnlopt-dev,
# whose CMake config (NLopt::nlopt) is the one find_package finds first; either library serves.
find_package(NLopt 2.7 REQUIRED CONFIG)
if(TARGET NLopt::nlopt_cxx)
  set(stt_nlopt NLopt::nlopt_cxx)
else()
  set(stt_nlopt NLopt::nlopt)
endif()
find_path(STT_NLOPT_CXX_INCLUDE nlopt.hpp HINTS ${NLOPT_INCLUDE_DIRS} REQUIRED)

add_library(stt_design design.cpp)
target_include_directories(stt_design PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                      PRIVATE ${STT_NLOPT_CXX_INCLUDE})
target_link_libraries(stt_design PUBLIC stt_sim PRIVATE ${stt_nlopt} yaml-cpp stt_warnings)

add_library(stt_design_command design_tool.cpp)
target_link_libraries(stt_design_command PUBLIC stt_design stt_scenario PRIVATE stt_warnings)

add_executable(stt_design_tool main.cpp)
set_target_properties(stt_design_tool PROPERTIES OUTPUT_NAME stt-design RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_design_tool PRIVATE stt_design_command stt_cli stt_warnings)
