add_executable(stt_bag_tool main.cpp)
set_target_properties(stt_bag_tool PROPERTIES OUTPUT_NAME stt-bag RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_bag_tool PRIVATE stt_bag stt_exit_codes CLI11::CLI11 stt_warnings)
