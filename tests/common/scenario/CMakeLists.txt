# Scenario loader, validation and random obstacles.
stt_add_test(scenario_test
  scenario_load_test.cpp
  scenario_errors_test.cpp
  random_obstacles_test.cpp)
target_link_libraries(scenario_test PRIVATE stt_scenario)
