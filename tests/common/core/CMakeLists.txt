stt_add_test(core_tests
  bounded_transform_test.cpp
  tube_test.cpp
  controller_test.cpp
  feasibility_test.cpp
  rt_stt_test.cpp
  obstacle_tracker_test.cpp
  demand_test.cpp)
target_link_libraries(core_tests PRIVATE stt_core)
