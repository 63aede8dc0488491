stt_add_test(stt_plant_test
  disturbance_test.cpp
  euler_test.cpp
  plant_test.cpp
  diff_drive_robot_test.cpp)
target_link_libraries(stt_plant_test PRIVATE stt_plant)
