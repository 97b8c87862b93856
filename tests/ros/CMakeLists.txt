# The ROS 1 plug-in end to end (tests/ros/ros_e2e_test.sh): skipped (exit 77) where the
# plug-in is not built or rosmaster / rospy are missing.
if(TARGET yagi_ros_plugin)
  set(YAGI_ROS_PLUGIN_FILE $<TARGET_FILE:yagi_ros_plugin>)
else()
  set(YAGI_ROS_PLUGIN_FILE "")
endif()
add_test(NAME ros.e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros_e2e_test.sh $<TARGET_FILE:yagi>
  ${PROJECT_SOURCE_DIR} "${YAGI_ROS_PLUGIN_FILE}")
set_tests_properties(ros.e2e PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
