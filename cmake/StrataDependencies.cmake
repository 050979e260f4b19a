# Every third-party package is found once, here, and used through imported targets.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM} CACHE STRING "" FORCE)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM} CACHE STRING "" FORCE)
endif()

include(StrataLibraryDependencies)

if(STRATA_BUILD_APPS)
  find_package(CLI11 CONFIG REQUIRED)
endif()
if(STRATA_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(STRATA_BUILD_BENCH)
  find_package(octomap CONFIG REQUIRED)
  # octomap 1.9 exports plain variables; wrap them once in an imported target.
  if(NOT TARGET strata_octomap)
    add_library(strata_octomap INTERFACE IMPORTED)
    target_include_directories(strata_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
    target_link_libraries(strata_octomap INTERFACE ${OCTOMAP_LIBRARIES})
  endif()
endif()

# viewer/ (issue 13): three.js r111 (UMD build) and its OrbitControls from Debian's libjs-three,
# compiled into strata and inlined into every page `strata view` writes, so pages need no network.
find_file(STRATA_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
find_file(STRATA_THREE_ORBIT_CONTROLS_JS OrbitControls.js
  PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH REQUIRED)
