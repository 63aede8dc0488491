# Shared pieces of the DDS services: entity creation, adapters, options, logging, signals.
find_package(fastrtps REQUIRED)
find_package(spdlog REQUIRED)

add_library(stt_dds
  src/adapters.cpp
  src/participant.cpp
  src/service.cpp)
target_include_directories(stt_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stt_dds PUBLIC stt_msgs stt_core stt_scenario stt_run fastrtps spdlog::spdlog
                                     CLI11::CLI11 Threads::Threads
                              PRIVATE stt_warnings)
target_compile_definitions(stt_dds PRIVATE
  STT_DEFAULT_PROFILE="${PROJECT_SOURCE_DIR}/deploy/profiles/loopback.xml")
