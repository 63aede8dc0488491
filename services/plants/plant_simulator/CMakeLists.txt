add_executable(stt_plant_sim main.cpp plant_io.cpp plant_simulator.cpp stack_report.cpp)
set_target_properties(stt_plant_sim PROPERTIES OUTPUT_NAME stt-plant-sim RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_plant_sim PRIVATE stt_dds stt_sim stt_warnings)
