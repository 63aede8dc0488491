# stt-replay: the library (the replay, the lockstep comparison; unit-tested) and the command line.
add_library(stt_replay_lib replay.cpp)
target_include_directories(stt_replay_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stt_replay_lib PUBLIC stt_bag stt_dds PRIVATE stt_warnings)

add_executable(stt_replay main.cpp)
set_target_properties(stt_replay PROPERTIES OUTPUT_NAME stt-replay RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_replay PRIVATE stt_replay_lib stt_warnings)
