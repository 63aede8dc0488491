# stt_msgs is a well-formed ROS 2 interface package (no ROS 2 needed): package.xml, one struct per
# msg/*.idl named after its file, constants in <Struct>_Constants, a unit comment on every field,
# the ament branch of idl/CMakeLists.txt calling rosidl_generate_interfaces on every file; and
# every planted defect reported.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME stt_msgs_package_is_well_formed
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/package_test.py
                 ${PROJECT_SOURCE_DIR}/idl --mutations --ament-cmake)
set_tests_properties(stt_msgs_package_is_well_formed PROPERTIES TIMEOUT 120)
stt_test_resources()
