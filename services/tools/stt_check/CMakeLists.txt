add_executable(stt_check_tool main.cpp)
set_target_properties(stt_check_tool PROPERTIES OUTPUT_NAME stt-check RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_check_tool PRIVATE stt_core stt_scenario stt_exit_codes CLI11::CLI11
                                             stt_warnings)
