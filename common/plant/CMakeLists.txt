# The plant configuration (plain structs, no Bullet): shared by the scenario loader and the plants.
add_library(stt_plant_config INTERFACE)
target_include_directories(stt_plant_config INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stt_plant_config INTERFACE stt_core)

# The simulated "unknown" plants (Bullet, double precision). Only simulators link this.
find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)
# Only the three libraries used, found one by one: BULLET_LIBRARIES also lists
# BulletInverseDynamics-float64, which Debian's libbullet-dev does not ship.
set(STT_BULLET_LIBRARIES)
foreach(lib BulletDynamics BulletCollision LinearMath)
  find_library(STT_${lib}_FLOAT64 NAMES ${lib}-float64
               HINTS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS} REQUIRED)
  list(APPEND STT_BULLET_LIBRARIES ${STT_${lib}_FLOAT64})
endforeach()
add_library(stt_plant
  src/disturbance.cpp
  src/euler.cpp
  src/plants.cpp
  src/diff_drive_robot.cpp)
target_include_directories(stt_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(stt_plant SYSTEM PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_compile_definitions(stt_plant PRIVATE BT_USE_DOUBLE_PRECISION)
target_link_libraries(stt_plant PUBLIC stt_core stt_plant_config PRIVATE ${STT_BULLET_LIBRARIES} stt_warnings)
set_target_properties(stt_plant PROPERTIES POSITION_INDEPENDENT_CODE ON)
