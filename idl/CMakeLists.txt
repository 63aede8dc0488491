# stt_msgs: the stack's messages as a ROS 2 interface package (package.xml, msg/<Struct>.idl). One
# set of IDL files serves two builds:
#  - colcon/ament (this folder is the top-level project and ament_cmake is found): rosidl generates
#    the ROS 2 type supports, against ROS 2's own std_msgs and builtin_interfaces;
#  - our build (add_subdirectory from the repository's top level, or standalone without ament):
#    fastddsgen generates Fast DDS types (-typeros2: ROS 2 type names stt_msgs::msg::dds_::<T>_),
#    with the two standard types taken from std/ (same layout as ROS 2's).
# Nothing generated is committed; everything lands under ${CMAKE_CURRENT_BINARY_DIR}.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(stt_msgs CXX)
  find_package(ament_cmake QUIET)
endif()

# Every message of msg/, one struct per file named after it (tests/idl/package_test.py checks
# that this list and msg/ agree).
set(STT_MSGS_TYPES
    PlantState
    ObstacleMeasurement
    ObstacleMeasurements
    ObstacleEstimate
    ObstacleEstimates
    Tube
    Command
    SimEvent
    Health
    RunControl)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR AND ament_cmake_FOUND)
  find_package(rosidl_default_generators REQUIRED)
  find_package(std_msgs REQUIRED)
  find_package(builtin_interfaces REQUIRED)
  set(interface_files)
  foreach(name IN LISTS STT_MSGS_TYPES)
    list(APPEND interface_files msg/${name}.idl)
  endforeach()
  rosidl_generate_interfaces(${PROJECT_NAME} ${interface_files}
                             DEPENDENCIES std_msgs builtin_interfaces)
  ament_export_dependencies(rosidl_default_runtime)
  ament_package()
  return()
endif()

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

# The messages include each other as "stt_msgs/msg/X.idl" (the form rosidl resolves), so fastddsgen
# reads copies staged under a folder named after the package.
set(STT_MSGS_STAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/idl_include)
set(STT_MSGS_STD_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/std)
set(STT_MSGS_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(STT_MSGS_INCLUDE_DIR ${STT_MSGS_GEN_DIR}/include)
set(STT_MSGS_OUT_DIR ${STT_MSGS_INCLUDE_DIR}/stt_msgs/msg)

set(idl_files)
set(staged_idl_files)
set(generated_files)
foreach(name IN LISTS STT_MSGS_TYPES)
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/msg/${name}.idl)
  list(APPEND staged_idl_files ${STT_MSGS_STAGE_DIR}/stt_msgs/msg/${name}.idl)
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
    list(APPEND generated_files ${STT_MSGS_OUT_DIR}/${name}${suffix})
  endforeach()
endforeach()
# The standard ROS 2 types of std/ (same layouts and type names as ROS 2's): the Header the
# messages carry, and those a robot bridge speaks (rt/cmd_vel, rt/odom; docs/BRIDGE.md).
set(STD_MSGS_TYPES
    builtin_interfaces/Time
    std_msgs/Header
    geometry_msgs/Vector3
    geometry_msgs/Twist
    geometry_msgs/Point
    geometry_msgs/Quaternion
    geometry_msgs/Pose
    geometry_msgs/PoseWithCovariance
    geometry_msgs/TwistWithCovariance
    nav_msgs/Odometry)
# fastddsgen -d writes every type of an IDL's includes into the one output folder; the standard
# types are moved to their package's folder afterwards, so the generated
# #include "std_msgs/msg/Header.h" resolves.
set(std_idl_files)
set(std_out_dirs)
set(move_std_commands)
foreach(entry IN LISTS STD_MSGS_TYPES)
  string(REPLACE "/" ";" parts ${entry})
  list(GET parts 0 pkg)
  list(GET parts 1 type)
  list(APPEND std_idl_files ${STT_MSGS_STD_IDL_DIR}/${pkg}/msg/${type}.idl)
  list(APPEND std_out_dirs ${STT_MSGS_INCLUDE_DIR}/${pkg}/msg)
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
    list(APPEND generated_files ${STT_MSGS_INCLUDE_DIR}/${pkg}/msg/${type}${suffix})
    list(APPEND move_std_commands COMMAND ${CMAKE_COMMAND} -E rename
         ${STT_MSGS_OUT_DIR}/${type}${suffix} ${STT_MSGS_INCLUDE_DIR}/${pkg}/msg/${type}${suffix})
  endforeach()
endforeach()
list(REMOVE_DUPLICATES std_out_dirs)

# One fastddsgen call for all files: an IDL's includes are regenerated with it, so separate calls
# per file would write the same outputs concurrently in a parallel build.
add_custom_command(
  OUTPUT ${generated_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${STT_MSGS_STAGE_DIR}/stt_msgs/msg ${STT_MSGS_OUT_DIR}
          ${std_out_dirs}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${idl_files} ${STT_MSGS_STAGE_DIR}/stt_msgs/msg
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -typeros2 -I ${STT_MSGS_STD_IDL_DIR} -I
          ${STT_MSGS_STAGE_DIR} -d ${STT_MSGS_OUT_DIR} ${staged_idl_files}
          ${std_idl_files}
  ${move_std_commands}
  DEPENDS ${idl_files} ${std_idl_files}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "fastddsgen: generating stt_msgs from ${CMAKE_CURRENT_SOURCE_DIR}/msg/*.idl"
  VERBATIM)

# Generated code: no stt_warnings (it is not ours and does not build warning-free).
add_library(stt_msgs ${generated_files})
# Consumers include "stt_msgs/msg/PlantStatePubSubTypes.h", "std_msgs/msg/HeaderPubSubTypes.h".
target_include_directories(stt_msgs SYSTEM PUBLIC $<BUILD_INTERFACE:${STT_MSGS_INCLUDE_DIR}>)
target_link_libraries(stt_msgs PUBLIC fastrtps fastcdr)
set_target_properties(stt_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The bridge's targets name the standard types' library; they are part of stt_msgs.
add_library(ros_std_msgs INTERFACE)
target_link_libraries(ros_std_msgs INTERFACE stt_msgs)
