# The recording tools' libraries without DDS entities (GoogleTest): stt-replay's remaps, window,
# time scaling and lockstep comparison; stt-record's topic filter and queue.
stt_add_test(stt_replay_test replay_test.cpp)
target_link_libraries(stt_replay_test PRIVATE stt_replay_lib)
stt_add_test(stt_record_test record_test.cpp)
target_link_libraries(stt_record_test PRIVATE stt_record_lib Threads::Threads)
