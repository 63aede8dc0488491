add_executable(stt_controller main.cpp)
set_target_properties(stt_controller PROPERTIES OUTPUT_NAME stt-controller RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_controller PRIVATE stt_dds stt_stages stt_warnings)
