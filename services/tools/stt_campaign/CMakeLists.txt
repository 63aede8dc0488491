# stt-campaign: certified random draws run through the in-process closed loop (docs/CAMPAIGN.md).
add_library(stt_campaign sampler.cpp campaign.cpp)
target_include_directories(stt_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stt_campaign PUBLIC stt_sim PRIVATE stt_warnings)

add_executable(stt_campaign_tool main.cpp)
set_target_properties(stt_campaign_tool PROPERTIES OUTPUT_NAME stt-campaign RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(stt_campaign_tool PRIVATE stt_campaign CLI11::CLI11 Threads::Threads stt_warnings)
