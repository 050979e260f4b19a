# Estimation: pose graph (g2o I/O, Ceres solver, SE-Sync objective), quality reports, Monte Carlo
# localization on MLS maps (mcl/), scan registration with PCL and Ceres (registration/) and the
# mapping pipeline that connects them (pipeline/).
strata_add_module(estimation
  SOURCES
    src/pose_graph/pose_graph.cpp
    src/pose_graph/g2o_io.cpp
    src/pose_graph/graph_components.cpp
    src/pose_graph/se_sync_objective.cpp
    src/pose_graph/chordal_initialization.cpp
    src/pose_graph/edge_residuals.cpp
    src/pose_graph/cost_functions.cpp
    src/pose_graph/ceres_graph.cpp
    src/pose_graph/pose_graph_solver.cpp
    src/pose_graph/position_uncertainty.cpp
    src/report/trajectory_error.cpp
    src/report/pose_graph_report.cpp
    src/report/report_json.cpp
    src/report/report_html.cpp
    src/report/svg_plots.cpp
    src/mcl/terrain_pose.cpp
    src/mcl/mcl.cpp
    src/registration/preprocess.cpp
    src/registration/point_index.cpp
    src/registration/local_planes.cpp
    src/registration/coarse_alignment.cpp
    src/registration/pose_refinement.cpp
    src/registration/registration_params.cpp
    src/registration/register_scans.cpp
    src/registration/registration_map_layer.cpp
    src/registration/register_scan_to_map.cpp
    src/pipeline/acceptance.cpp
    src/pipeline/scan_store.cpp
    src/pipeline/graph_edges.cpp
    src/pipeline/loop_closure.cpp
    src/pipeline/metascan.cpp
    src/pipeline/odometry_tilt.cpp
    src/pipeline/pipeline_params.cpp
    src/pipeline/mapping_pipeline.cpp
  PUBLIC_DEPS strata::mapping strata::data Eigen3::Eigen
  PRIVATE_DEPS Ceres::ceres strata_pcl
)

# PCL's SVD transformation estimation inlines Eigen::umeyama into this file, where GCC 12 reports a
# false -Warray-bounds inside SSE intrinsics (PCL's own headers are SYSTEM, the inlined code is not).
set_source_files_properties(src/registration/coarse_alignment.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
