strata_add_test_suite(data
  SOURCES
    trajectory_test.cpp
    threedtk_reader_test.cpp
    pcd_io_test.cpp
    analytic_scene_test.cpp
    atomic_file_test.cpp
    xml_depth_test.cpp
    scan_source_test.cpp
    scan_log_source_test.cpp
    threedtk_source_test.cpp
    kitti_source_test.cpp
    pcd_folder_source_test.cpp
  DEPS strata::data
)
