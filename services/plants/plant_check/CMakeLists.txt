add_executable(stt_plant_check main.cpp)
set_target_properties(stt_plant_check PROPERTIES OUTPUT_NAME stt-plant-check RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_plant_check PRIVATE stt_dds stt_warnings)
