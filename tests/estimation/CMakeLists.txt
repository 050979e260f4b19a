strata_add_test_suite(estimation
  SOURCES
    g2o_io_test.cpp
    edge_residuals_test.cpp
    pose_graph_solver_test.cpp
    trajectory_error_test.cpp
    report_test.cpp
    se_sync_benchmarks_test.cpp
    mcl_test.cpp
    registration_real_data_test.cpp
    registration_synthetic_test.cpp
    registration_weak_directions_test.cpp
    preprocess_test.cpp
    cloud_readers_test.cpp
    derived_layers_test.cpp
    mapping_pipeline_test.cpp
    pipeline_limits_test.cpp
    pipeline_localize_test.cpp
  DEPS strata::estimation strata::mapping strata::data strata::sim strata::robot
)
target_compile_definitions(estimation_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
