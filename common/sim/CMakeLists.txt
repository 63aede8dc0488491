# The in-process closed loop and the run outputs (summary.json, trace.csv, obstacles.csv).
add_library(stt_sim
  src/closed_loop.cpp
  src/run_outputs.cpp)
target_include_directories(stt_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stt_sim PUBLIC stt_core stt_scenario stt_plant PRIVATE stt_warnings)
