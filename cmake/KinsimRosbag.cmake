# Debian 12's ROS 1 packages (librosbag-storage-dev, libsensor-msgs-dev, libtf2-msgs-dev,
# libgeometry-msgs-dev) for the bag module of `kinsim render --layout rosbag`. Their CMake
# configs pull in catkin and ament (which need ament's Python packages) and rosbag_storage.pc
# requires a pluginlib.pc that Debian does not ship, so headers and libraries are found
# directly. rosbag/bag.h includes pluginlib, which Debian installs ROS 2 style, one folder per
# package under /usr/include.
# Defines kinsim_ros: an interface target with those include folders (as system headers, so
# their warnings stay out of ours) and libraries.
set(KINSIM_ROS_REQUIRED)
set(KINSIM_ROS_INCLUDE_DIRS)
# package:header pairs; pluginlib and the ROS 2 packages it uses sit one folder deeper.
foreach(pair rosbag_storage:rosbag/bag.h sensor_msgs:sensor_msgs/PointCloud2.h
    tf2_msgs:tf2_msgs/TFMessage.h geometry_msgs:geometry_msgs/TransformStamped.h
    pluginlib:pluginlib/class_loader.hpp class_loader:class_loader/class_loader.hpp
    rcutils:rcutils/allocator.h rcpputils:rcpputils/filesystem_helper.hpp
    ament_index_cpp:ament_index_cpp/get_package_prefix.hpp)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 package)
  list(GET pair 1 header)
  find_path(KINSIM_ROS_${package}_INCLUDE_DIR ${header} PATH_SUFFIXES ${package})
  list(APPEND KINSIM_ROS_REQUIRED KINSIM_ROS_${package}_INCLUDE_DIR)
  list(APPEND KINSIM_ROS_INCLUDE_DIRS ${KINSIM_ROS_${package}_INCLUDE_DIR})
endforeach()
set(KINSIM_ROS_LIBRARIES)
foreach(library rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  find_library(KINSIM_ROS_${library}_LIBRARY ${library})
  list(APPEND KINSIM_ROS_REQUIRED KINSIM_ROS_${library}_LIBRARY)
  list(APPEND KINSIM_ROS_LIBRARIES ${KINSIM_ROS_${library}_LIBRARY})
endforeach()
list(REMOVE_DUPLICATES KINSIM_ROS_INCLUDE_DIRS)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(KinsimRosbag REQUIRED_VARS ${KINSIM_ROS_REQUIRED}
  REASON_FAILURE_MESSAGE
    "install librosbag-storage-dev libsensor-msgs-dev libtf2-msgs-dev libgeometry-msgs-dev")
if(NOT KinsimRosbag_FOUND)
  message(FATAL_ERROR "the ROS bag layout's packages are missing (./build.sh installs them)")
endif()
add_library(kinsim_ros INTERFACE)
foreach(dir ${KINSIM_ROS_INCLUDE_DIRS})
  # -isystem /usr/include would break the standard library's #include_next.
  if(NOT dir STREQUAL "/usr/include")
    target_include_directories(kinsim_ros SYSTEM INTERFACE ${dir})
  endif()
endforeach()
target_link_libraries(kinsim_ros INTERFACE ${KINSIM_ROS_LIBRARIES})
