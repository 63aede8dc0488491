add_executable(stt_world main.cpp)
set_target_properties(stt_world PROPERTIES OUTPUT_NAME stt-world RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_world PRIVATE stt_dds stt_warnings)
