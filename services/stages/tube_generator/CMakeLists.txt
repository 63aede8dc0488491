add_executable(stt_tube_generator main.cpp checkpoint.cpp tube_generator.cpp)
set_target_properties(stt_tube_generator PROPERTIES OUTPUT_NAME stt-tube-generator RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_tube_generator PRIVATE stt_dds stt_stages stt_warnings)
