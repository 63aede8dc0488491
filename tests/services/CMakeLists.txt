# Tests of the distributed stack. Every DDS test uses its own domain id and, when STT_NO_OFFHOST
# names the loopback guard (a command that runs its arguments in a fresh network namespace and
# fails if a packet leaves loopback), runs inside it. deploy/run-tests.sh finds the guard and
# passes it here (and runs the whole ctest inside it too); without it, run ctest in the guard.

# The process/SHM library of launch.sh and the stack tests, with stand-ins (no DDS). A reap_all
# that never sends SIGKILL hangs on its stand-in: the timeout turns that into a failure.
add_test(NAME stt_processes_lib
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/processes_lib_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(stt_processes_lib PROPERTIES TIMEOUT 60)

if(NOT STT_BUILD_DDS)
  stt_test_resources()
  return()
endif()

stt_add_test(stt_dds_adapters_test adapters_test.cpp)
# The service skeleton's middleware-free pieces.
stt_add_test(stt_dds_skeleton_test seq_join_test.cpp realtime_buffer_test.cpp input_watch_test.cpp
             latency_histogram_test.cpp)
target_include_directories(stt_dds_skeleton_test PRIVATE ${PROJECT_SOURCE_DIR}/services/lib/dds/include)
target_link_libraries(stt_dds_skeleton_test PRIVATE Threads::Threads)
# The loop every stage runs (StageLoop), driven by a fake stage.
stt_add_test(stt_dds_skeleton_stage_loop_test stage_loop_test.cpp)
target_link_libraries(stt_dds_skeleton_stage_loop_test PRIVATE stt_dds)
target_link_libraries(stt_dds_adapters_test PRIVATE stt_dds)
# The participant options the services and the tools share (AddParticipantOptions).
stt_add_test(stt_dds_participant_options_test participant_options_test.cpp)
target_link_libraries(stt_dds_participant_options_test PRIVATE stt_dds)
stt_add_test(stt_topic_format_test topic_format_test.cpp)
target_link_libraries(stt_topic_format_test PRIVATE stt_topic_commands)
# stt-plant-check's rules without DDS (the check itself: plant_check.sh).
stt_add_test(stt_plant_check_test plant_check_test.cpp)
target_link_libraries(stt_plant_check_test PRIVATE stt_plant_check_lib)

set(STT_NO_OFFHOST "$ENV{STT_NO_OFFHOST}"
    CACHE FILEPATH "Loopback guard wrapped around every DDS test (empty: none)")
if(STT_NO_OFFHOST)
  if(NOT EXISTS "${STT_NO_OFFHOST}")
    message(FATAL_ERROR "STT_NO_OFFHOST = ${STT_NO_OFFHOST} does not exist")
  endif()
  set(stt_guard ${STT_NO_OFFHOST} --)
else()
  message(STATUS "DDS tests are not wrapped in a loopback guard (STT_NO_OFFHOST empty): "
                 "run ctest inside one")
  set(stt_guard)
endif()

# Participant/profile tests open DDS participants (domains 71, 72, 74): run them in the guard.
add_executable(stt_dds_profiles_test profiles_test.cpp)
target_link_libraries(stt_dds_profiles_test PRIVATE stt_dds GTest::gtest GTest::gtest_main
                                                    stt_warnings)
target_compile_definitions(stt_dds_profiles_test PRIVATE STT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME stt_dds_profiles COMMAND ${stt_guard} $<TARGET_FILE:stt_dds_profiles_test>)
# The tube generator's persisted checkpoint across a restart (domain 191): run in the guard.
add_executable(stt_dds_tube_checkpoint_test checkpoint_test.cpp
                                            ${PROJECT_SOURCE_DIR}/services/stages/tube_generator/checkpoint.cpp)
target_include_directories(stt_dds_tube_checkpoint_test PRIVATE ${PROJECT_SOURCE_DIR}/services/stages/tube_generator)
target_link_libraries(stt_dds_tube_checkpoint_test PRIVATE stt_dds stt_stages GTest::gtest
                                                           GTest::gtest_main stt_warnings)
target_compile_definitions(stt_dds_tube_checkpoint_test PRIVATE STT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME stt_dds_tube_checkpoint COMMAND ${stt_guard} $<TARGET_FILE:stt_dds_tube_checkpoint_test>)

set(stt_dds_bins stt_plant_sim stt_obstacle_tracker stt_tube_generator stt_controller)
set(stt_env STT_BIN_DIR=${PROJECT_BINARY_DIR}/bin STT_SOURCE_DIR=${PROJECT_SOURCE_DIR})
function(stt_add_stack_test name domain script timeout)
  add_test(NAME ${name}
           COMMAND ${stt_guard} bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${domain} ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${stt_env}" TIMEOUT ${timeout})
endfunction()

stt_add_stack_test(stt_dds_lockstep_equality 61 lockstep_equality.sh 900)
# Each case study through the full stack, first seconds only (about 300 lockstep steps/s).
stt_add_stack_test(stt_dds_lockstep_equality_mobile_robot_2d 65 lockstep_equality.sh 900
                   ${PROJECT_SOURCE_DIR}/deploy/scenarios/mobile_robot_2d.yaml 4.0)
stt_add_stack_test(stt_dds_lockstep_equality_quadrotor_3d 66 lockstep_equality.sh 900
                   ${PROJECT_SOURCE_DIR}/deploy/scenarios/quadrotor_3d.yaml 4.0)
stt_add_stack_test(stt_dds_lockstep_equality_spacecraft 67 lockstep_equality.sh 900
                   ${PROJECT_SOURCE_DIR}/deploy/scenarios/spacecraft_attitude.yaml 4.0)
stt_add_stack_test(stt_dds_lockstep_equality_comparison_rt_stt 68 lockstep_equality.sh 900
                   ${PROJECT_SOURCE_DIR}/deploy/scenarios/comparison_rt_stt.yaml 4.0)
# Same verdict and exit code in-process and through the stack, every shipped scenario.
stt_add_stack_test(stt_dds_verdict_equality 73 verdict_equality.sh 1200)
# The lockstep plant refuses a command beyond its input bound (its own scenario copy has a
# smaller bounds.tau_max than the stages').
stt_add_stack_test(stt_dds_lockstep_refuses_beyond_bound 76 lockstep_refuses_beyond_bound.sh 300)
stt_add_stack_test(stt_dds_bad_config 62 bad_config.sh 300)
stt_add_stack_test(stt_dds_realtime_2d 63 realtime_run.sh 1000)
set_tests_properties(stt_dds_realtime_2d PROPERTIES LABELS long)
stt_add_stack_test(stt_dds_kill_restart 64 kill_restart.sh 1000)
set_tests_properties(stt_dds_kill_restart PROPERTIES LABELS long)
# Realtime: a tube generator killed at about 3 s and restarted resumes from its persisted
# checkpoint (rt/stt/tube_checkpoint), continuing the last tube before the kill.
stt_add_stack_test(stt_dds_realtime_tube_checkpoint_resume 190 realtime_tube_checkpoint.sh 1000)
set_tests_properties(stt_dds_realtime_tube_checkpoint_resume PROPERTIES LABELS long)
# The same secured (DDS-Security; the permissions make-keys.sh grants).
stt_add_stack_test(stt_dds_security_realtime_tube_checkpoint_resume 192 realtime_tube_checkpoint.sh
                   1000)
set_property(TEST stt_dds_security_realtime_tube_checkpoint_resume APPEND PROPERTY ENVIRONMENT
             STT_CHECKPOINT_SECURE=1)
set_tests_properties(stt_dds_security_realtime_tube_checkpoint_resume PROPERTIES LABELS long)
# Realtime: a killed tube generator, then plant, noticed by the controller within the liveliness
# lease; the controller brakes, then exits with a fault after --stale-fault.
stt_add_stack_test(stt_dds_realtime_liveliness 120 realtime_liveliness.sh 300)
# Realtime: a killed obstacle tracker, noticed by the tube generator (no tube from stale
# estimates, health DEGRADED, a fault after --stale-fault); the controller brakes.
stt_add_stack_test(stt_dds_realtime_tracker_loss 121 realtime_tracker_loss.sh 300)
# Multi-host profile (Discovery Server) between two network namespaces the test creates inside
# the guard: server, plant and tracker on "host A" (192.168.50.1), tube generator and controller
# on "host B" (192.168.50.2); lockstep trace must equal stt-sim's. Exit 77 = no netns support.
stt_add_stack_test(stt_dds_multihost_discovery_server 69 multihost_namespaces.sh 600)
set_tests_properties(stt_dds_multihost_discovery_server PROPERTIES SKIP_RETURN_CODE 77)

# stt-topic list/info/echo/hz on a live lockstep stack.
stt_add_stack_test(stt_topic_tool 100 topic_tool.sh 300)
# deploy/plot_run.py on a rosbag2 sqlite3 bag of a lockstep run (captured with stt-topic).
stt_add_stack_test(stt_plot_run_reads_a_bag 101 plot_bag.sh 600)

# Ctrl-C on a terminal (SIGINT to launch.sh's process group) leaves no process, no SHM file.
stt_add_stack_test(stt_dds_ctrl_c_cleanup 70 ctrl_c.sh 300)

# The plant contract (docs/BRIDGE.md): the stack through stt-diffdrive-bridge and the Bullet
# robot stt-diffdrive-sim, with stt-world as the obstacle source (realtime, about a minute each).
stt_add_stack_test(stt_dds_diffdrive_run 170 diffdrive_run.sh 600)
# A second task, while the robot injects an odometry dropout (100 ms), a sample back in time and a
# jump every 4 s: the task is met and exactly the bad samples are rejected.
stt_add_stack_test(stt_dds_diffdrive_run_with_odometry_faults 174 diffdrive_run.sh 600
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/diffdrive_2d_up_left.yaml 4)
stt_add_stack_test(stt_dds_diffdrive_watchdog 171 diffdrive_watchdog.sh 300)
set_tests_properties(stt_dds_diffdrive_run stt_dds_diffdrive_run_with_odometry_faults
                     stt_dds_diffdrive_watchdog PROPERTIES LABELS long)
stt_add_stack_test(stt_dds_ros_types_capture 172 ros_types_capture.sh 120)
set_tests_properties(stt_dds_ros_types_capture PROPERTIES SKIP_RETURN_CODE 77)
stt_add_stack_test(stt_dds_plant_check 173 plant_check.sh 400)
# DDS-Security (deploy/security/make-keys.sh, --secure; docs/SECURITY.md), domains 150-159. Each
# test makes its own keys in its work folder. stt-test-publisher is the intruder of the tests.
add_executable(stt_test_publisher security/test_publisher.cpp)
target_link_libraries(stt_test_publisher PRIVATE stt_dds stt_warnings)
set_target_properties(stt_test_publisher PROPERTIES OUTPUT_NAME stt-test-publisher
                                                    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# A missing, expired or mismatched file: exit 2 naming the file, before any entity exists.
stt_add_stack_test(stt_dds_security_bad_files 150 security/bad_files.sh 300)
# The secured stack meets the 2-D case (trace equal to stt-sim's) while an unauthenticated and an
# authenticated-but-not-permitted participant try to publish rt/stt/command.
stt_add_stack_test(stt_dds_security_stack_2d 151 security/secure_stack.sh 600)
# Loopback capture (tcpdump + tshark) of a plain and a secured run: clear samples in the plain
# one (the control), none in the secured one.
stt_add_stack_test(stt_dds_security_capture 152 security/capture.sh 600)
# Secured across two network namespaces ("hosts" joined by a veth) with the initial-peers
# profile (Fast DDS 2.9.1 has no secured Discovery Server): lockstep trace equal to stt-sim's,
# no clear sample on the veth. Then keys of another CA on host B: nothing matches across.
stt_add_stack_test(stt_dds_security_multihost 153 multihost_namespaces.sh 300)
stt_add_stack_test(stt_dds_security_multihost_foreign_ca_is_refused 154 multihost_namespaces.sh
                   300)
set_property(TEST stt_dds_security_multihost stt_dds_security_multihost_foreign_ca_is_refused
             APPEND PROPERTY ENVIRONMENT STT_MH_SECURE=1 STT_MH_DISCOVERY=peers STT_MH_BUDGET=240)
set_property(TEST stt_dds_security_multihost_foreign_ca_is_refused APPEND PROPERTY ENVIRONMENT
             STT_MH_FOREIGN_CA=1)
set_tests_properties(stt_dds_security_multihost stt_dds_security_multihost_foreign_ca_is_refused
                     PROPERTIES SKIP_RETURN_CODE 77)
# Faults (docs/FAULTS.md). The kill matrix: SIGKILL of each process at a random step (seed
# printed; STT_KILL_SEED=... reruns it), lockstep (a named fault, exit 4) and realtime (launch.sh
# restarts the stage, the run brakes and meets the task; the plant's death is a fault), with no
# hang, no process and no /dev/shm file left, readable outputs. About 15 s (lockstep) and 25 s
# (realtime) each.
set(stt_kill_domain 131)
foreach(mode lockstep realtime)
  foreach(victim tracker tube controller plant)
    stt_add_stack_test(stt_dds_kill_${mode}_${victim} ${stt_kill_domain} kill_matrix.sh 300
                       ${mode} ${victim})
    math(EXPR stt_kill_domain "${stt_kill_domain} + 1")
  endforeach()
endforeach()
# Two launches on one domain at once, different scenarios: own partitions, no foreign sample,
# both traces equal stt-sim's.
stt_add_stack_test(stt_dds_two_stacks_on_one_domain 139 two_stacks.sh 600)
# Lossy network: Fast DDS's test UDPv4 transport dropping 10% / 25% of DATA submessages.
stt_add_stack_test(stt_dds_lossy_10_lockstep_trace_is_bit_identical 140 lossy_network.sh 600 10
                   lockstep)
stt_add_stack_test(stt_dds_lossy_25_lockstep_trace_is_bit_identical 141 lossy_network.sh 600 25
                   lockstep)
# (the short realtime scenario: the task is met in about 11.5 s of wall time)
stt_add_stack_test(stt_dds_lossy_10_realtime_meets_the_2d_case 142 lossy_network.sh 1000 10
                   realtime ${CMAKE_CURRENT_SOURCE_DIR}/data/realtime_short.yaml)
stt_add_stack_test(stt_dds_lossy_25_realtime_meets_the_2d_case 143 lossy_network.sh 1000 25
                   realtime ${CMAKE_CURRENT_SOURCE_DIR}/data/realtime_short.yaml)
# A realtime run while busy loops saturate every core: only braking, no bound violated.
stt_add_stack_test(stt_dds_realtime_under_cpu_load_only_brakes 144 cpu_load.sh 600)
set_tests_properties(stt_dds_lossy_10_realtime_meets_the_2d_case
                     stt_dds_lossy_25_realtime_meets_the_2d_case
                     stt_dds_realtime_under_cpu_load_only_brakes PROPERTIES LABELS long)
# Recording and replay (ROS 2 bags): tests/services/bag, domains 110-119.
add_subdirectory(bag)
# The recording tools' libraries (no DDS entity).
add_subdirectory(recording)

# Garbage flood on rt/stt/plant_state during a realtime run (docs/FUZZING.md).
add_executable(stt_flood_plant_state flood_plant_state.cpp)
target_link_libraries(stt_flood_plant_state PRIVATE stt_dds stt_warnings)
stt_add_stack_test(stt_dds_flood_plant_state 160 flood.sh 1000 $<TARGET_FILE:stt_flood_plant_state>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/realtime_short.yaml)
set_tests_properties(stt_dds_flood_plant_state PROPERTIES LABELS long)

# The realtime runs held to the un-degraded guarantee (the funnel, the lockstep run's bounds, the
# controller's full rate) run alone: beside a CPU-bound test of the other ctest slot (a long
# campaign) the 2-core machine has no core left for the stack's five 1 kHz processes, and the
# run degrades by braking, as stt_dds_realtime_under_cpu_load_only_brakes checks it may.
set_tests_properties(stt_dds_realtime_2d stt_dds_realtime_tube_checkpoint_resume
                     stt_dds_security_realtime_tube_checkpoint_resume stt_dds_flood_plant_state
                     PROPERTIES RUN_SERIAL TRUE)

# Scheduling (deploy/run-tests.sh runs ctest with tests/ctest_resources.json: 4 "cpus" slots for
# the 2 cores). A lockstep stack test takes 1 slot: its processes wait on each other's samples
# more than they compute, and its trace does not depend on timing, so several run at once. A
# realtime stack test (1 kHz loops that must get a core when they wake) takes 3, so at most one
# other test runs beside it, and the lock keeps realtime stacks apart also when ctest is run
# without the resource file. The tests above that are RUN_SERIAL run alone.
set(stt_realtime_stack_tests
    stt_dds_realtime_2d stt_dds_kill_restart stt_dds_realtime_tube_checkpoint_resume
    stt_dds_security_realtime_tube_checkpoint_resume stt_dds_realtime_liveliness
    stt_dds_realtime_tracker_loss stt_dds_diffdrive_run stt_dds_diffdrive_run_with_odometry_faults
    stt_dds_diffdrive_watchdog stt_dds_ros_types_capture stt_dds_plant_check
    stt_dds_kill_realtime_tracker stt_dds_kill_realtime_tube stt_dds_kill_realtime_controller
    stt_dds_kill_realtime_plant stt_dds_lossy_10_realtime_meets_the_2d_case
    stt_dds_lossy_25_realtime_meets_the_2d_case stt_dds_realtime_under_cpu_load_only_brakes
    stt_dds_flood_plant_state)
set_tests_properties(${stt_realtime_stack_tests} PROPERTIES RESOURCE_GROUPS cpus:3
                                                            RESOURCE_LOCK stt_dds_cpu)
# The tests that check /dev/shm for the Fast DDS files their own processes left (Ctrl-C, the kill
# matrix, the process library's stand-ins) run alone: a stack test beside them has files there too.
set(stt_shm_checking_tests stt_processes_lib stt_dds_ctrl_c_cleanup)
foreach(mode lockstep realtime)
  foreach(victim tracker tube controller plant)
    list(APPEND stt_shm_checking_tests stt_dds_kill_${mode}_${victim})
  endforeach()
endforeach()
set_tests_properties(${stt_shm_checking_tests} PROPERTIES RUN_SERIAL TRUE)
stt_test_resources()
