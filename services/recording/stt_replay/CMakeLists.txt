add_executable(stt_replay main.cpp)
set_target_properties(stt_replay PROPERTIES OUTPUT_NAME stt-replay RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_replay PRIVATE stt_bag stt_dds stt_warnings)
