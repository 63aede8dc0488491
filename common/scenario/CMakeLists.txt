# Scenario files: YAML parsing and validation (the only I/O of the method's inputs).
add_library(stt_scenario
  src/scenario.cpp
  src/obstacles.cpp
  src/scenario_writer.cpp
  src/scenario_keys.cpp)
target_include_directories(stt_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stt_scenario PUBLIC stt_core stt_plant_config PRIVATE yaml-cpp stt_warnings)
set_target_properties(stt_scenario PROPERTIES POSITION_INDEPENDENT_CODE ON)
