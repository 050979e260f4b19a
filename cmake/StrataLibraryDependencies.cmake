# The third-party packages the strata libraries link, each found once and used through imported
# targets (wrapped once where a package gives only variables). Included by the build and by the
# installed strataConfig.cmake, so that a consumer of the installed libraries gets the same.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
# viewer/ reads paths.json of exploration runs; apps/ and bench/ write JSON.
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(Ceres 2 REQUIRED)

# planning/: OMPL 1.5 gives variables; wrap them once. Only its own include folder goes in:
# OMPL_INCLUDE_DIRS also lists /usr/include, which as a SYSTEM folder breaks #include_next.
find_package(ompl REQUIRED)
if(NOT TARGET strata_ompl)
  add_library(strata_ompl INTERFACE IMPORTED)
  target_include_directories(strata_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
  target_link_libraries(strata_ompl INTERFACE ${OMPL_LIBRARIES})
endif()

# robot/ (issue 3): urdfdom for the URDF model; urdfdom 3.0 exports per-library targets without
# one umbrella, and the Gazebo sensor block is read with the TinyXML that urdfdom itself links.
find_package(urdfdom CONFIG REQUIRED)
find_library(STRATA_TINYXML_LIBRARY tinyxml REQUIRED)
find_path(STRATA_TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
if(NOT TARGET strata_urdfdom)
  add_library(strata_urdfdom INTERFACE IMPORTED)
  target_include_directories(strata_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS}
    ${STRATA_TINYXML_INCLUDE_DIR})
  target_link_libraries(strata_urdfdom INTERFACE urdfdom::urdfdom_model ${STRATA_TINYXML_LIBRARY})
endif()

# robot/sim (issue 3): SDFormat worlds, one Embree scene, meshes through assimp; Embree's config
# finds TBB, which the simulator also uses to cast lines in parallel.
find_package(sdformat12 CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)

# data/ scan logs (issue 3): sensor.yaml.
find_package(yaml-cpp CONFIG REQUIRED)

# estimation/ registration (issue 5): PCL filters, kd-tree and ICP/GICP. PCL 1.13 gives variables;
# wrap them once. Its headers are SYSTEM so their warnings stay out of our builds.
find_package(PCL 1.13 REQUIRED COMPONENTS common filters kdtree search registration)
if(NOT TARGET strata_pcl)
  add_library(strata_pcl INTERFACE IMPORTED)
  target_include_directories(strata_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(strata_pcl INTERFACE ${PCL_DEFINITIONS})
  target_link_libraries(strata_pcl INTERFACE ${PCL_LIBRARIES})
endif()

# ros/ (issue 12): optional; sets STRATA_HAVE_ROS and the strata_ros_deps target.
include("${CMAKE_CURRENT_LIST_DIR}/StrataRos.cmake")
