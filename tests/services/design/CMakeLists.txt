# stt-design: its library (GoogleTest) and the tool end to end on a small fast scenario.
stt_add_test(stt_design_test design_test.cpp)
target_link_libraries(stt_design_test PRIVATE stt_design)

add_test(NAME stt_design_tool
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/design_tool.sh $<TARGET_FILE:stt_design_tool>
                 $<TARGET_FILE:stt_check_tool> $<TARGET_FILE:stt_sim_tool> ${PROJECT_SOURCE_DIR})
set_tests_properties(stt_design_tool PROPERTIES TIMEOUT 600)

# The shipped designs: certified, task met, and safe with other seeds.
add_test(NAME stt_designed_scenarios
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/designed_scenarios.sh
                 $<TARGET_FILE:stt_check_tool> $<TARGET_FILE:stt_sim_tool> ${PROJECT_SOURCE_DIR})
set_tests_properties(stt_designed_scenarios PROPERTIES TIMEOUT 900)

# The command's texts and choice (no search).
stt_add_test(stt_design_tool_test design_tool_test.cpp)
target_link_libraries(stt_design_tool_test PRIVATE stt_design_command)
stt_test_resources()
