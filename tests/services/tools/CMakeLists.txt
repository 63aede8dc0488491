# End-to-end tests of the command-line tools stt-check and stt-sim (no DDS involved).
add_test(NAME stt_tools_exit_codes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes.sh $<TARGET_FILE:stt_check_tool>
                 $<TARGET_FILE:stt_sim_tool> ${PROJECT_SOURCE_DIR})
set_tests_properties(stt_tools_exit_codes PROPERTIES TIMEOUT 600)
stt_test_resources()
