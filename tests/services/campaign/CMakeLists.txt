# stt-campaign: the sampler (GoogleTest) and small campaigns per plant end to end. The small ones
# run in seconds; the `long` ones are a few hundred runs per plant.
stt_add_test(campaign_sampler_test sampler_test.cpp)
target_link_libraries(campaign_sampler_test PRIVATE stt_campaign)

set(stt_campaign_script ${CMAKE_CURRENT_SOURCE_DIR}/campaign.sh)
function(stt_add_campaign_test name timeout)
  add_test(NAME ${name}
           COMMAND bash ${stt_campaign_script} ${ARGN} $<TARGET_FILE:stt_campaign_tool>
                   $<TARGET_FILE:stt_sim_tool> ${PROJECT_SOURCE_DIR})
  # --jobs 2: two stt-sim processes at a time.
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} SKIP_RETURN_CODE 77
                                          RESOURCE_GROUPS cpus:2)
endfunction()

foreach(plant planar quadrotor spacecraft)
  # 8 runs, 40 s cap, the certificate (with its sampled_funnel rows): any violation fails.
  stt_add_campaign_test(stt_campaign_small_${plant} 300 small ${plant} 8)
  stt_add_campaign_test(stt_campaign_long_${plant} 7200 small ${plant} 300)
  # A soak, not a default test: deploy/run-tests.sh runs it with STT_CI_SOAK=1.
  set_tests_properties(stt_campaign_long_${plant} PROPERTIES LABELS "long;soak")
endforeach()
# A plant outside its stated bounds: violations, exit 3, failures/<index>.yaml that stt-sim
# reproduces.
stt_add_campaign_test(stt_campaign_failure_path 300 failures)
# The continuous-time certificate (--continuous-time): every violation it lets through has a
# sampled_funnel index >= 1, stt-check refuses its failure file, stt-sim reproduces it.
stt_add_campaign_test(stt_campaign_sampled_data_gap 300 gap)
stt_add_campaign_test(stt_campaign_bad_options 60 options)
stt_add_campaign_test(stt_campaign_plot 120 plot)
stt_test_resources()
