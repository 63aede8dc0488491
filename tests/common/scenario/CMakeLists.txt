# Scenario loader, validation and random obstacles.
stt_add_test(scenario_test
  scenario_load_test.cpp
  scenario_errors_test.cpp
  random_obstacles_test.cpp
  parameter_table_test.cpp
  scenario_writer_test.cpp)
# yaml-cpp: the table test writes mutated files from the parsed valid ones.
target_link_libraries(scenario_test PRIVATE stt_scenario yaml-cpp)
