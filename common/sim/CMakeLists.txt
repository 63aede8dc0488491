# The stack's stages as pure steps and the law factories: no plant, no Bullet, no middleware.
# Every DDS stage but the plant simulator links this and stt_run only.
add_library(stt_stages src/stages.cpp src/tube_resume.cpp)
target_include_directories(stt_stages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stt_stages PUBLIC stt_core stt_scenario PRIVATE stt_warnings)
set_target_properties(stt_stages PROPERTIES POSITION_INDEPENDENT_CODE ON)

# What a run is (record, verdict, exit codes, output files) and the simulated world around the
# plant (true obstacles, measurements). No Bullet.
find_package(nlohmann_json 3 REQUIRED)
add_library(stt_run src/certificate_monitor.cpp src/run.cpp src/run_outputs.cpp src/world.cpp)
target_include_directories(stt_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stt_run PUBLIC stt_core stt_scenario stt_exit_codes
                              nlohmann_json::nlohmann_json
                              PRIVATE stt_warnings)
set_target_properties(stt_run PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The in-process closed loop with the simulated plant (links Bullet through stt_plant).
add_library(stt_sim src/closed_loop.cpp)
target_include_directories(stt_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stt_sim PUBLIC stt_run stt_stages stt_plant PRIVATE stt_warnings)
