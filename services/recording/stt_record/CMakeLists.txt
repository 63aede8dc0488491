# stt-record: the library (discovery, the topic filter, the writer thread; unit-tested parts) and
# the command line.
add_library(stt_record_lib record.cpp)
target_include_directories(stt_record_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stt_record_lib PUBLIC stt_bag stt_dds PRIVATE stt_warnings)

add_executable(stt_record main.cpp)
set_target_properties(stt_record PROPERTIES OUTPUT_NAME stt-record RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_record PRIVATE stt_record_lib stt_warnings)
target_compile_definitions(stt_record PRIVATE
  STT_IDL_DIR="${PROJECT_SOURCE_DIR}/idl")
