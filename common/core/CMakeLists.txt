# The paper's mathematics: Eigen only (no DDS, no logging, no I/O).
add_library(stt_core
  src/bounded_transform.cpp
  src/tube.cpp
  src/controller.cpp
  src/feasibility.cpp
  src/rt_stt.cpp
  src/obstacle_tracker.cpp
  src/parameters.cpp
  src/diff_drive.cpp
  src/input_bound.cpp)
target_include_directories(stt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stt_core PUBLIC Eigen3::Eigen PRIVATE stt_warnings)
set_target_properties(stt_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
