# IDL types of the distributed stack (one file per topic family), generated at build time with
# fastddsgen (-typeros2: ROS 2 type names stt_msgs::msg::dds_::<Type>_). Nothing generated is
# committed; the sources land in ${CMAKE_CURRENT_BINARY_DIR}/generated.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

set(STT_MSGS_IDLS Header PlantState ObstacleMeasurements ObstacleEstimates Tube Command
                  SimEvents Health RunControl)
set(STT_MSGS_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(STT_MSGS_INCLUDE_DIR ${STT_MSGS_GEN_DIR}/include)
set(STT_MSGS_OUT_DIR ${STT_MSGS_INCLUDE_DIR}/stt_msgs/msg)

set(idl_files)
set(generated_sources)
set(generated_headers)
foreach(name IN LISTS STT_MSGS_IDLS)
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  list(APPEND generated_sources ${STT_MSGS_OUT_DIR}/${name}.cxx
                                ${STT_MSGS_OUT_DIR}/${name}PubSubTypes.cxx)
  list(APPEND generated_headers ${STT_MSGS_OUT_DIR}/${name}.h
                                ${STT_MSGS_OUT_DIR}/${name}PubSubTypes.h)
endforeach()

# One fastddsgen call for all files: an IDL's includes (Header.idl) are regenerated with it, so
# separate calls per file would write the same outputs concurrently in a parallel build.
add_custom_command(
  OUTPUT ${generated_sources} ${generated_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${STT_MSGS_OUT_DIR}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -typeros2 -I ${CMAKE_CURRENT_SOURCE_DIR}
          -d ${STT_MSGS_OUT_DIR} ${idl_files}
  DEPENDS ${idl_files}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "fastddsgen: generating stt_msgs from ${CMAKE_CURRENT_SOURCE_DIR}/*.idl"
  VERBATIM)

# Generated code: no stt_warnings (it is not ours and does not build warning-free).
add_library(stt_msgs ${generated_sources} ${generated_headers})
# Consumers include "stt_msgs/msg/PlantStatePubSubTypes.h"; the generated files include each
# other by bare name ("Header.h"), hence the second directory.
target_include_directories(stt_msgs SYSTEM PUBLIC $<BUILD_INTERFACE:${STT_MSGS_INCLUDE_DIR}>
                                                  $<BUILD_INTERFACE:${STT_MSGS_OUT_DIR}>)
target_link_libraries(stt_msgs PUBLIC fastrtps fastcdr)
set_target_properties(stt_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The standard ROS 2 messages a robot bridge speaks (rt/cmd_vel, rt/odom; docs/BRIDGE.md), with
# ROS 2's exact layouts and type names (-typeros2: geometry_msgs::msg::dds_::Twist_), from
# idl/std/<pkg>/msg/<Type>.idl. One fastddsgen call writes every type flat into one folder; the
# headers are copied to <pkg>/msg/ because the generated code includes "<pkg>/msg/<Type>.h".
set(ROS_STD_IDLS builtin_interfaces/Time std_msgs/Header geometry_msgs/Vector3 geometry_msgs/Twist
                 geometry_msgs/Point geometry_msgs/Quaternion geometry_msgs/Pose
                 geometry_msgs/PoseWithCovariance geometry_msgs/TwistWithCovariance nav_msgs/Odometry)
set(ROS_STD_SRC_DIR ${CMAKE_CURRENT_SOURCE_DIR}/std)
set(ROS_STD_FLAT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated_std/flat)
set(ROS_STD_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated_std/include)
set(ros_std_idl_files)
set(ros_std_sources)
set(ros_std_headers)
set(ros_std_copies)
foreach(entry IN LISTS ROS_STD_IDLS)
  string(REPLACE "/" ";" parts ${entry})
  list(GET parts 0 pkg)
  list(GET parts 1 type)
  list(APPEND ros_std_idl_files ${ROS_STD_SRC_DIR}/${pkg}/msg/${type}.idl)
  list(APPEND ros_std_sources ${ROS_STD_FLAT_DIR}/${type}.cxx ${ROS_STD_FLAT_DIR}/${type}PubSubTypes.cxx)
  foreach(h ${type}.h ${type}PubSubTypes.h)
    list(APPEND ros_std_headers ${ROS_STD_INCLUDE_DIR}/${pkg}/msg/${h})
    list(APPEND ros_std_copies COMMAND ${CMAKE_COMMAND} -E copy ${ROS_STD_FLAT_DIR}/${h}
                               ${ROS_STD_INCLUDE_DIR}/${pkg}/msg/${h})
  endforeach()
endforeach()
set(ros_std_mkdirs)
foreach(pkg builtin_interfaces std_msgs geometry_msgs nav_msgs)
  list(APPEND ros_std_mkdirs COMMAND ${CMAKE_COMMAND} -E make_directory ${ROS_STD_INCLUDE_DIR}/${pkg}/msg)
endforeach()
add_custom_command(
  OUTPUT ${ros_std_sources} ${ros_std_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ROS_STD_FLAT_DIR}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -typeros2 -I ${ROS_STD_SRC_DIR} -d ${ROS_STD_FLAT_DIR}
          ${ros_std_idl_files}
  ${ros_std_mkdirs}
  ${ros_std_copies}
  DEPENDS ${ros_std_idl_files}
  WORKING_DIRECTORY ${ROS_STD_SRC_DIR}
  COMMENT "fastddsgen: generating the ROS 2 standard messages from ${ROS_STD_SRC_DIR}"
  VERBATIM)
add_library(ros_std_msgs ${ros_std_sources} ${ros_std_headers})
target_include_directories(ros_std_msgs SYSTEM PUBLIC $<BUILD_INTERFACE:${ROS_STD_INCLUDE_DIR}>
                                        PRIVATE ${ROS_STD_FLAT_DIR})
target_link_libraries(ros_std_msgs PUBLIC fastrtps fastcdr)
set_target_properties(ros_std_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
