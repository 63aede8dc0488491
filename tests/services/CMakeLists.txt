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
  return()
endif()

stt_add_test(stt_dds_adapters_test adapters_test.cpp)
# The service skeleton's middleware-free pieces.
stt_add_test(stt_dds_skeleton_test seq_join_test.cpp realtime_buffer_test.cpp)
target_include_directories(stt_dds_skeleton_test PRIVATE ${PROJECT_SOURCE_DIR}/services/dds_common/include)
target_link_libraries(stt_dds_skeleton_test PRIVATE Threads::Threads)
target_link_libraries(stt_dds_adapters_test PRIVATE stt_dds)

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

# Participant/profile tests open DDS participants (domains 71, 72): run them in the guard.
add_executable(stt_dds_profiles_test profiles_test.cpp)
target_link_libraries(stt_dds_profiles_test PRIVATE stt_dds GTest::gtest GTest::gtest_main
                                                    stt_warnings)
target_compile_definitions(stt_dds_profiles_test PRIVATE STT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME stt_dds_profiles COMMAND ${stt_guard} $<TARGET_FILE:stt_dds_profiles_test>)

set(stt_dds_bins stt_plant_sim stt_obstacle_tracker stt_tube_generator stt_controller)
set(stt_env STT_BIN_DIR=${PROJECT_BINARY_DIR}/bin STT_SOURCE_DIR=${PROJECT_SOURCE_DIR})
function(stt_add_stack_test name domain script timeout)
  add_test(NAME ${name}
           COMMAND ${stt_guard} bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${domain} ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${stt_env}" TIMEOUT ${timeout}
                                          RESOURCE_LOCK stt_dds_cpu)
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
stt_add_stack_test(stt_dds_bad_config 62 bad_config.sh 300)
stt_add_stack_test(stt_dds_realtime_2d 63 realtime_run.sh 1000)
set_tests_properties(stt_dds_realtime_2d PROPERTIES LABELS long)
stt_add_stack_test(stt_dds_kill_restart 64 kill_restart.sh 1000)
set_tests_properties(stt_dds_kill_restart PROPERTIES LABELS long)
# Multi-host profile (Discovery Server) between two network namespaces the test creates inside
# the guard: server, plant and tracker on "host A" (192.168.50.1), tube generator and controller
# on "host B" (192.168.50.2); lockstep trace must equal stt-sim's. Exit 77 = no netns support.
stt_add_stack_test(stt_dds_multihost_discovery_server 69 multihost_namespaces.sh 600)
set_tests_properties(stt_dds_multihost_discovery_server PROPERTIES SKIP_RETURN_CODE 77)

# Ctrl-C on a terminal (SIGINT to launch.sh's process group) leaves no process, no SHM file.
stt_add_stack_test(stt_dds_ctrl_c_cleanup 70 ctrl_c.sh 300)

# Garbage flood on rt/stt/plant_state during a realtime run (docs/FUZZING.md).
add_executable(stt_flood_plant_state flood_plant_state.cpp)
target_link_libraries(stt_flood_plant_state PRIVATE stt_dds stt_warnings)
stt_add_stack_test(stt_dds_flood_plant_state 160 flood.sh 1000 $<TARGET_FILE:stt_flood_plant_state>)
set_tests_properties(stt_dds_flood_plant_state PROPERTIES LABELS long)
