# stt-record: the library (discovery, the topic filter, the writer thread; unit-tested parts) and
# the command line.
stt_add_recording_tool(stt_record stt-record record.cpp)
target_link_libraries(stt_record PRIVATE stt_cli)
target_compile_definitions(stt_record PRIVATE
  STT_IDL_DIR="${PROJECT_SOURCE_DIR}/idl")
