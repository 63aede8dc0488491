# ROS 2 bags (rosbag2 sqlite3 layout) without ROS 2, and the raw-payload DDS type of the recorder
# and the replayer (no per-type code).
find_package(fastrtps REQUIRED)
find_package(SQLite3 REQUIRED)

add_library(stt_bag src/bag.cpp src/bag_info.cpp src/dds_qos.cpp src/raw_type.cpp)
target_include_directories(stt_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stt_bag PUBLIC fastrtps SQLite::SQLite3 yaml-cpp stt_exit_codes PRIVATE stt_warnings)
