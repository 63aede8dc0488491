# The distributed stack over Fast DDS (included from services/CMakeLists.txt with STT_BUILD_DDS).
add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/dds_common ${CMAKE_CURRENT_BINARY_DIR}/dds_common)
add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/plant_simulator ${CMAKE_CURRENT_BINARY_DIR}/plant_simulator)
add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/obstacle_tracker ${CMAKE_CURRENT_BINARY_DIR}/obstacle_tracker)
add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/tube_generator ${CMAKE_CURRENT_BINARY_DIR}/tube_generator)
add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/controller ${CMAKE_CURRENT_BINARY_DIR}/controller)
add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/stt_topic ${CMAKE_CURRENT_BINARY_DIR}/stt_topic)
