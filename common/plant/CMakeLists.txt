# The simulated "unknown" plants (Bullet, double precision). Only simulators link this.
find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)
add_library(stt_plant
  src/disturbance.cpp
  src/plants.cpp)
target_include_directories(stt_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(stt_plant SYSTEM PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_compile_definitions(stt_plant PRIVATE BT_USE_DOUBLE_PRECISION)
target_link_libraries(stt_plant PUBLIC stt_core stt_scenario PRIVATE ${BULLET_LIBRARIES} stt_warnings)
set_target_properties(stt_plant PROPERTIES POSITION_INDEPENDENT_CODE ON)
