# The exit codes of every tool and process, one table (header only, no dependency).
add_library(stt_exit_codes INTERFACE)
target_include_directories(stt_exit_codes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
