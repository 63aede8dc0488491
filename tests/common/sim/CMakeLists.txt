stt_add_test(closed_loop_tests certificate_monitor_test.cpp closed_loop_test.cpp run_outputs_test.cpp
             run_test.cpp sampled_data_test.cpp body_torque_test.cpp
             domain_monitor_test.cpp)
target_link_libraries(closed_loop_tests PRIVATE stt_sim)

# The paper's case studies run to the end: minutes of simulated time each, so a label of their own.
stt_add_test(case_study_tests case_study_test.cpp)
target_link_libraries(case_study_tests PRIVATE stt_sim)

# The restarted tube generator's resume from its checkpoint (stages only, no Bullet).
stt_add_test(tube_resume_tests tube_resume_test.cpp)
target_link_libraries(tube_resume_tests PRIVATE stt_stages)

# The controller stage's command from a tube sample of another instant (stages only, no Bullet).
stt_add_test(controller_stage_tests controller_stage_test.cpp)
target_link_libraries(controller_stage_tests PRIVATE stt_stages)
