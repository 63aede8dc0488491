add_executable(stt_sim_tool main.cpp)
set_target_properties(stt_sim_tool PROPERTIES OUTPUT_NAME stt-sim RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_sim_tool PRIVATE stt_sim CLI11::CLI11 stt_warnings)
