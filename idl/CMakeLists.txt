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

