strata_add_module(sim
  SOURCES
    src/shapes.cpp
    src/mesh_loader.cpp
    src/world_loader.cpp
    src/ray_caster.cpp
    src/lidar.cpp
    src/terrain.cpp
    src/simulated_robot.cpp
    src/ground_truth.cpp
    src/scan_drive.cpp
  PUBLIC_DEPS strata::robot strata::mapping strata::data Eigen3::Eigen
  PRIVATE_DEPS sdformat12::sdformat12 embree assimp::assimp TBB::tbb strata_urdfdom
)
