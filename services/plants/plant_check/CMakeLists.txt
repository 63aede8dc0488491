# stt-plant-check: the library (the conformance check; its pure parts unit-tested) and the main.
add_library(stt_plant_check_lib plant_check.cpp)
target_include_directories(stt_plant_check_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stt_plant_check_lib PUBLIC stt_dds PRIVATE stt_warnings)

add_executable(stt_plant_check main.cpp)
set_target_properties(stt_plant_check PROPERTIES OUTPUT_NAME stt-plant-check RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_plant_check PRIVATE stt_plant_check_lib stt_warnings)
