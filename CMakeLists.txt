cmake_minimum_required(VERSION 3.22)
# C is enabled because PCL's VTK config on Debian 12 needs MPI::MPI_C.
project(strata VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRATA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(STRATA_BUILD_APPS "Build the strata command-line program" ON)
option(STRATA_BUILD_BENCH "Build the benchmarks (need liboctomap-dev)" ON)
option(STRATA_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; ASan + UBSan everywhere)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(StrataTarget)
include(StrataDependencies)
include(StrataFuzz)

add_subdirectory(data)
add_subdirectory(mapping)
add_subdirectory(estimation)
add_subdirectory(planning)
add_subdirectory(robot)
add_subdirectory(exploration)
add_subdirectory(viewer)
if(STRATA_HAVE_ROS)
  add_subdirectory(ros)
endif()

if(STRATA_BUILD_APPS)
  add_subdirectory(apps)
endif()

# `cmake --install` gives the libraries, their headers and strataConfig.cmake: another project
# finds them with find_package(strata) and links strata::mapping, strata::planning, ...
include(CMakePackageConfigHelpers)
set(STRATA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/strata)
install(EXPORT strataTargets NAMESPACE strata:: DESTINATION ${STRATA_CMAKE_DIR})
configure_package_config_file(cmake/strataConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/strataConfig.cmake
  INSTALL_DESTINATION ${STRATA_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/strataConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/strataConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/strataConfigVersion.cmake
  cmake/StrataLibraryDependencies.cmake cmake/StrataRos.cmake DESTINATION ${STRATA_CMAKE_DIR})
if(STRATA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(STRATA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(STRATA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
