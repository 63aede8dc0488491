# Bags: stt-record, stt-bag, stt-replay (docs/RECORDING.md). DDS tests run in the loopback guard
# with their own domain ids (110-119).
# The recorder's loss count: gaps in each writer's sequence numbers.
stt_add_test(stt_bag_seq_gaps_test seq_gaps_test.cpp)
target_link_libraries(stt_bag_seq_gaps_test PRIVATE stt_bag)
# What stt-bag info prints, of a bag written by the test.
stt_add_test(stt_bag_info_test bag_info_test.cpp)
target_link_libraries(stt_bag_info_test PRIVATE stt_bag)

add_executable(stt_bag_plant_states plant_states.cpp)
target_link_libraries(stt_bag_plant_states PRIVATE stt_bag stt_msgs stt_warnings)

# A type the recorder was not built with: generated here, for this test only.
set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe_generated)
add_custom_command(
  OUTPUT ${probe_dir}/Probe.cxx ${probe_dir}/Probe.h ${probe_dir}/ProbePubSubTypes.cxx
         ${probe_dir}/ProbePubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${probe_dir}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -typeros2 -d ${probe_dir}
          ${CMAKE_CURRENT_SOURCE_DIR}/Probe.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Probe.idl
  COMMENT "fastddsgen: the test-only Probe type"
  VERBATIM)
add_executable(stt_bag_probe probe.cpp ${probe_dir}/Probe.cxx ${probe_dir}/ProbePubSubTypes.cxx)
target_include_directories(stt_bag_probe SYSTEM PRIVATE ${probe_dir})
target_link_libraries(stt_bag_probe PRIVATE fastrtps fastcdr)

# The stack tests' function (tests/services/CMakeLists.txt) with the bag tools' helpers in the
# environment: this directory's stt_env is the parent's plus these.
list(APPEND stt_env STT_BAG_PLANT_STATES=$<TARGET_FILE:stt_bag_plant_states>
     STT_BAG_PROBE=$<TARGET_FILE:stt_bag_probe>)

# A lockstep run of the 2-D case study recorded; counts equal the steps, plant states equal
# trace.csv; replayed as the plant into fresh stages, equal to the recording.
stt_add_stack_test(stt_bag_record_replay_2d 110 record_replay.sh 600
                 ${PROJECT_SOURCE_DIR}/deploy/scenarios/mobile_robot_2d.yaml 3.0)
# SIGKILL of the recorder mid-run: the bag opens, loses at most the open batch.
stt_add_stack_test(stt_bag_sigkill 111 sigkill.sh 600)
# A topic type the recorder was not built with is recorded and replayed.
stt_add_stack_test(stt_bag_unknown_type 112 unknown_type.sh 300)
# Every bad input of stt-record, stt-bag and stt-replay: its message and exit code.
stt_add_stack_test(stt_bag_bad_input 113 bad_input.sh 300)
# stt-replay's --rate, --loop, --remap, --start-offset, --duration and --start-paused, each
# measured from what it publishes.
stt_add_stack_test(stt_bag_replay_options 117 replay_options.sh 300)
# A secured stack (launch.sh --secure --record): the secured recorder stores every step, a
# secured stt-topic echoes; a recorder and an stt-topic without keys get nothing.
stt_add_stack_test(stt_bag_secure_record 115 secure_record.sh 600)
# The recorder stopped for 0.5 s during a realtime run at 1 kHz: what it loses, it reports.
stt_add_stack_test(stt_bag_stall_loss 116 stall_loss.sh 600)
# Foxglove's reader (npm, installed by deploy/run-tests.sh) decodes every message from the bag's
# stored definitions. Exit 77 = node is not installed.
stt_add_stack_test(stt_bag_foxglove_reader 114 foxglove_reader.sh 600
                 ${CMAKE_CURRENT_SOURCE_DIR}/../bag_reader)
set_tests_properties(stt_bag_foxglove_reader PROPERTIES SKIP_RETURN_CODE 77)
# A realtime run (tests/services/CMakeLists.txt, "Scheduling").
set_tests_properties(stt_bag_stall_loss PROPERTIES RESOURCE_GROUPS cpus:3 RESOURCE_LOCK stt_dds_cpu)
stt_test_resources()
