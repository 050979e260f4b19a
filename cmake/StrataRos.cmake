# ros/ (issue 12): ROS 1 as Debian 12 packages it. roscpp and tf2_ros come with pkg-config files;
# rosbag's headers pull in pluginlib and class_loader, which Debian ships as ament packages whose
# CMake configs need ament's Python modules, so their include folders are named here instead.
# STRATA_HAVE_ROS is set when everything is present; the module and its nodes are skipped
# otherwise (scripts/install_deps.sh installs the packages).
option(STRATA_ROS "Build ros/ (strata::ros, strata_explore_node, strata_sim_node) when ROS 1 is installed" ON)
set(STRATA_HAVE_ROS FALSE)
if(STRATA_ROS)
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(STRATA_ROS_PC QUIET IMPORTED_TARGET roscpp tf2_ros tf2)
  endif()
  find_library(STRATA_ROSBAG_LIB rosbag)
  find_library(STRATA_ROSBAG_STORAGE_LIB rosbag_storage)
  find_library(STRATA_CLASS_LOADER_LIB class_loader)
  find_path(STRATA_ROSBAG_INCLUDE rosbag/bag.h)
  find_path(STRATA_STD_SRVS_INCLUDE std_srvs/Trigger.h)
  find_path(STRATA_PLUGINLIB_INCLUDE pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
  find_path(STRATA_CLASS_LOADER_INCLUDE class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
  find_path(STRATA_RCPPUTILS_INCLUDE rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
  find_path(STRATA_RCUTILS_INCLUDE rcutils/types.h PATH_SUFFIXES rcutils)
  find_path(STRATA_AMENT_INDEX_INCLUDE ament_index_cpp/get_package_prefix.hpp
    PATH_SUFFIXES ament_index_cpp)
  find_program(STRATA_ROSMASTER rosmaster)
  if(STRATA_ROS_PC_FOUND AND STRATA_ROSBAG_LIB AND STRATA_ROSBAG_STORAGE_LIB AND STRATA_CLASS_LOADER_LIB
     AND STRATA_ROSBAG_INCLUDE AND STRATA_STD_SRVS_INCLUDE AND STRATA_PLUGINLIB_INCLUDE
     AND STRATA_CLASS_LOADER_INCLUDE AND STRATA_RCPPUTILS_INCLUDE AND STRATA_RCUTILS_INCLUDE
     AND STRATA_AMENT_INDEX_INCLUDE AND STRATA_ROSMASTER)
    set(STRATA_HAVE_ROS TRUE)
    if(NOT TARGET strata_ros_deps)
      add_library(strata_ros_deps INTERFACE IMPORTED)
      # SYSTEM: ROS headers are not ours to warn about.
      target_include_directories(strata_ros_deps SYSTEM INTERFACE ${STRATA_PLUGINLIB_INCLUDE}
        ${STRATA_CLASS_LOADER_INCLUDE} ${STRATA_RCPPUTILS_INCLUDE} ${STRATA_RCUTILS_INCLUDE}
        ${STRATA_AMENT_INDEX_INCLUDE})
      target_link_libraries(strata_ros_deps INTERFACE PkgConfig::STRATA_ROS_PC ${STRATA_ROSBAG_LIB}
        ${STRATA_ROSBAG_STORAGE_LIB} ${STRATA_CLASS_LOADER_LIB})
    endif()
    message(STATUS "strata: ROS 1 found; building ros/ and its nodes")
  else()
    message(STATUS "strata: ROS 1 not found (scripts/install_deps.sh installs it); ros/ is skipped")
  endif()
endif()
