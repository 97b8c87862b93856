# The ROS 1 system interface (docs/ros.md).
#
# yagi_ros_mapping — the mapping file and the message catalog — needs no ROS: it is always
# built, so the mapping's validation is tested on every machine. The plug-in itself,
# libyagi_ros_plugin.so, needs roscpp and the std_msgs, geometry_msgs and std_srvs headers
# (Debian 12: libroscpp-dev libstd-msgs-dev libgeometry-msgs-dev libstd-srvs-dev); without
# them it is skipped with a message and the rest of the build is unaffected. It is written
# beside the yagi binary, where `--backend ros:MAPPING.json` looks for it.
add_library(yagi_ros_mapping STATIC mapping.cpp message_catalog.cpp)
target_include_directories(yagi_ros_mapping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(yagi_ros_mapping PUBLIC yagi_backend_support PRIVATE yagi_warnings)
set_target_properties(yagi_ros_mapping PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

option(YAGI_ROS "Build the ROS 1 system-interface plug-in when roscpp is installed" ON)
if(NOT YAGI_ROS)
  message(STATUS "YAGI_ROS is OFF: the ROS plug-in is not built")
  return()
endif()
pkg_check_modules(YAGI_ROSCPP QUIET IMPORTED_TARGET roscpp std_msgs geometry_msgs std_srvs)
if(NOT YAGI_ROSCPP_FOUND)
  message(STATUS "roscpp, std_msgs, geometry_msgs or std_srvs not found (pkg-config): the ROS "
    "plug-in is not built and the ROS tests are skipped")
  return()
endif()
find_package(Threads REQUIRED)

add_library(yagi_ros_plugin MODULE ros_plugin.cpp)
target_link_libraries(yagi_ros_plugin PRIVATE yagi_ros_mapping PkgConfig::YAGI_ROSCPP
  Threads::Threads yagi_warnings)
# Only the factory is exported. roscpp cannot be unloaded and loaded again in one process
# (its singletons and exit handlers live in the loaded code), so the plug-in stays loaded.
# C++17: the message headers generated for ROS Noetic use std::allocator<void>::rebind, which
# C++20 removed. The plug-in boundary (std::string, std::vector, std::map) has the same
# libstdc++ ABI in both standards.
set_target_properties(yagi_ros_plugin PROPERTIES CXX_STANDARD 17 CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:yagi>)
target_link_options(yagi_ros_plugin PRIVATE LINKER:-z,nodelete)
