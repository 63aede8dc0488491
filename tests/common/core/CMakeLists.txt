stt_add_test(core_tests
  bounded_transform_test.cpp
  tube_test.cpp
  controller_test.cpp
  feasibility_test.cpp
  rt_stt_test.cpp
  obstacle_tracker_test.cpp
  parameters_test.cpp
  demand_test.cpp
  run_time_base_test.cpp
  diff_drive_test.cpp
  input_bound_test.cpp
  tube_extrapolation_test.cpp
  tube_enclosure_test.cpp)
# stt_scenario: the case studies' parameter sets are read from their files (test_parameters.hpp).
target_link_libraries(core_tests PRIVATE stt_core stt_scenario)

# docs/SCENARIO.md is generated from the parameter table and checked in; this test keeps it so.
add_executable(stt_scenario_doc scenario_doc/main.cpp)
set_target_properties(stt_scenario_doc PROPERTIES OUTPUT_NAME stt-scenario-doc
                                                  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_scenario_doc PRIVATE stt_core stt_warnings)
add_test(NAME scenario_doc_is_current
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:stt_scenario_doc>
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/SCENARIO.md -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/scenario_doc/check_doc.cmake)
stt_test_resources()
