# stt-topic: list / info / echo / hz on the topics of a running stack (like `ros2 topic`).
add_library(stt_topic_format echo_format.cpp)
target_include_directories(stt_topic_format PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stt_topic_format PUBLIC stt_msgs PRIVATE stt_warnings)

# The commands on a discovery participant (their pure parts unit-tested); the main holds the
# command line.
add_library(stt_topic_commands topic_commands.cpp)
target_include_directories(stt_topic_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stt_topic_commands PUBLIC stt_topic_format stt_bag stt_dds PRIVATE stt_warnings)

add_executable(stt_topic main.cpp)
set_target_properties(stt_topic PROPERTIES OUTPUT_NAME stt-topic RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_topic PRIVATE stt_topic_commands stt_warnings)
