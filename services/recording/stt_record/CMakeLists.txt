add_executable(stt_record main.cpp)
set_target_properties(stt_record PROPERTIES OUTPUT_NAME stt-record RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_record PRIVATE stt_bag stt_dds stt_warnings)
target_compile_definitions(stt_record PRIVATE
  STT_IDL_DIR="${PROJECT_SOURCE_DIR}/idl")
