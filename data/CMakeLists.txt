strata_add_module(data
  SOURCES
    src/atomic_file.cpp
    src/xml_depth.cpp
    src/parse_error.cpp
    src/trajectory.cpp
    src/threedtk_reader.cpp
    src/pcd_io.cpp
    src/analytic_scene.cpp
    src/tilt_scan_pattern.cpp
    src/scan_log.cpp
    src/vtk_reader.cpp
    src/kitti_reader.cpp
    src/kitti_poses.cpp
    src/indexed_source.cpp
    src/scan_source.cpp
    src/scan_log_source.cpp
    src/threedtk_source.cpp
    src/kitti_source.cpp
    src/pcd_folder_source.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp
)
