strata_add_module(robot
  SOURCES
    src/laser_spec.cpp
    src/robot_model.cpp
    src/gazebo_sensor.cpp
    src/urdf_loader.cpp
    src/urdf_values.cpp
    src/scan_pattern.cpp
    src/scan_assembler.cpp
    src/robot.cpp
  PUBLIC_DEPS strata::data Eigen3::Eigen
  PRIVATE_DEPS strata_urdfdom
)
add_subdirectory(sim)
