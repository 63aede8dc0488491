# Shared pieces of the DDS services: entity creation, adapters, options, logging, signals.
find_package(fastrtps REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenSSL REQUIRED)  # checks of the DDS-Security files (src/security.cpp)

add_library(stt_dds
  src/adapters.cpp
  src/participant.cpp
  src/security.cpp
  src/service.cpp
  src/stage_loop.cpp)
target_include_directories(stt_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stt_dds PUBLIC stt_cli stt_msgs stt_core stt_scenario stt_run fastrtps spdlog::spdlog
                                     CLI11::CLI11 Threads::Threads
                              PRIVATE stt_warnings OpenSSL::Crypto)
target_compile_definitions(stt_dds PRIVATE
  STT_DEFAULT_PROFILE="${PROJECT_SOURCE_DIR}/deploy/profiles/loopback.xml"
  STT_ENDPOINT_PROFILE="${PROJECT_SOURCE_DIR}/deploy/profiles/endpoints.xml")
