#include "visit_estimation.hpp"

#include "visit_mapping.hpp"

namespace strata::apps::config {

void visit(Visitor& v, estimation::PreprocessParams& p) {
  v.value("min_range", p.min_range);
  v.value("max_range", p.max_range);
  v.value("voxel_size", p.voxel_size);
  v.value("approximate", p.approximate);
}

void visit(Visitor& v, estimation::CoarseParams& p) {
  using estimation::CoarseMethod;
  v.enumeration(
      "method", p.method,
      {{CoarseMethod::none, "none"}, {CoarseMethod::icp, "icp"}, {CoarseMethod::gicp, "gicp"}});
  v.value("voxel_size", p.voxel_size);
  v.value("max_correspondence_distance", p.max_correspondence_distance);
  v.value("max_iterations", p.max_iterations);
  v.value("transformation_epsilon", p.transformation_epsilon);
  v.value("map_radius", p.map_radius);
}

void visit(Visitor& v, estimation::RefineParams& p) {
  using estimation::ResidualLoss;
  using estimation::ScanMetric;
  v.enumeration("metric", p.metric,
                {{ScanMetric::point_to_plane, "point_to_plane"},
                 {ScanMetric::point_to_point, "point_to_point"}});
  v.value("max_correspondence_distance", p.max_correspondence_distance);
  v.value("max_iterations", p.max_iterations);
  v.value("solver_iterations", p.solver_iterations);
  v.value("subsample_points", p.subsample_points);
  v.enumeration("loss", p.loss, {{ResidualLoss::huber, "huber"}, {ResidualLoss::cauchy, "cauchy"}});
  v.value("loss_scale", p.loss_scale);
  v.value("translation_tolerance", p.translation_tolerance);
  v.value("rotation_tolerance", p.rotation_tolerance);
  v.value("plane_neighbours", p.plane_neighbours);
  v.value("max_plane_variation", p.max_plane_variation);
  v.value("wall_search_cells", p.wall_search_cells);
  v.value("max_wall_distance", p.max_wall_distance);
  v.value("max_height_distance", p.max_height_distance);
  v.value("inlier_distance", p.inlier_distance);
  v.value("min_correspondences", p.min_correspondences);
  v.value("min_inlier_ratio", p.min_inlier_ratio);
  v.value("degeneracy_threshold", p.degeneracy_threshold);
  v.value("min_direction_support", p.min_direction_support);
}

void visit(Visitor& v, estimation::RegistrationParams& p) {
  v.section("coarse", p.coarse);
  v.section("refine", p.refine);
}

void visit(Visitor& v, estimation::OdometryNoise& p) {
  v.value("rot_per_rot", p.rot_per_rot);
  v.value("rot_per_trans", p.rot_per_trans);
  v.value("trans_per_trans", p.trans_per_trans);
  v.value("trans_per_rot", p.trans_per_rot);
}

void visit(Visitor& v, estimation::MclParams& p) {
  v.value("num_particles", p.num_particles);
  v.value("global_particles", p.global_particles);
  v.section("motion", p.motion);
  v.value("max_beams", p.max_beams);
  v.value("sigma_hit", p.sigma_hit);
  v.value("sigma_hit_global", p.sigma_hit_global);
  v.value("outlier_probability", p.outlier_probability);
  v.value("independent_beams", p.independent_beams);
  v.value("global_min_ess", p.global_min_ess);
  v.value("roughen_xy", p.roughen_xy);
  v.value("roughen_yaw", p.roughen_yaw);
  v.value("horizontal_thickness", p.horizontal_thickness);
  v.value("resample_ess_ratio", p.resample_ess_ratio);
  v.value("alpha_slow", p.alpha_slow);
  v.value("alpha_fast", p.alpha_fast);
  v.value("kidnap_ratio", p.kidnap_ratio);
  v.value("local_ratio", p.local_ratio);
  v.value("local_sigma_xy", p.local_sigma_xy);
  v.value("local_sigma_yaw", p.local_sigma_yaw);
  v.value("converged_xy", p.converged_xy);
  v.value("converged_yaw", p.converged_yaw);
  v.value("update_margin_cells", p.update_margin_cells);
  v.value("seed", p.seed);
}

void visit(Visitor& v, estimation::PoseGraphSolveParams& p) {
  using estimation::CostModel;
  using estimation::RobustLoss;
  v.enumeration("cost", p.cost,
                {{CostModel::mahalanobis, "mahalanobis"}, {CostModel::chordal, "chordal"}});
  v.value("chordal_initialization", p.chordal_initialization);
  v.enumeration(
      "loop_closure_loss", p.loop_closure_loss,
      {{RobustLoss::none, "none"}, {RobustLoss::huber, "huber"}, {RobustLoss::cauchy, "cauchy"}});
  v.value("loss_scale", p.loss_scale);
  v.value("max_iterations", p.max_iterations);
  v.value("function_tolerance", p.function_tolerance);
  v.value("gradient_tolerance", p.gradient_tolerance);
  v.value("parameter_tolerance", p.parameter_tolerance);
  v.value("num_threads", p.num_threads);
}

void visit(Visitor& v, estimation::AcceptanceParams& p) {
  v.value("min_inlier_ratio", p.min_inlier_ratio);
  v.value("max_fitness", p.max_fitness);
  v.value("max_translation", p.max_translation);
  v.value("max_translation_per_metre", p.max_translation_per_metre);
  v.value("max_rotation", p.max_rotation);
  v.value("max_rotation_per_metre", p.max_rotation_per_metre);
  v.value("max_translation_after_localization", p.max_translation_after_localization);
  v.value("min_localization_beams", p.min_localization_beams);
  v.value("retry_heading_step", p.retry_heading_step);
  v.value("retry_heading_steps", p.retry_heading_steps);
}

void visit(Visitor& v, estimation::LoopClosureParams& p) {
  v.value("enabled", p.enabled);
  v.value("search_radius", p.search_radius);
  v.value("min_separation", p.min_separation);
  v.value("max_candidates", p.max_candidates);
  v.value("retry_after", p.retry_after);
  v.value("voxel_size", p.voxel_size);
  v.value("min_inlier_ratio", p.min_inlier_ratio);
  v.value("max_fitness", p.max_fitness);
  v.value("max_translation", p.max_translation);
  v.value("max_rotation", p.max_rotation);
}

void visit(Visitor& v, estimation::OdometryEdgeNoise& p) {
  v.value("translation_per_metre", p.translation_per_metre);
  v.value("translation_floor", p.translation_floor);
  v.value("yaw_per_metre", p.yaw_per_metre);
  v.value("yaw_per_radian", p.yaw_per_radian);
  v.value("rotation_floor", p.rotation_floor);
  v.value("vertical", p.vertical);
  v.value("tilt", p.tilt);
}

void visit(Visitor& v, estimation::MetascanParams& p) {
  v.value("scans", p.scans);
  v.value("voxel_size", p.voxel_size);
  v.value("refinement_rounds", p.refinement_rounds);
  v.value("refinement_radius", p.refinement_radius);
}

void visit(Visitor& v, estimation::MappingPipelineParams& p) {
  v.section("map", p.map);
  v.section("insert", p.insert);
  v.section("traversability", p.traversability);
  v.section("preprocess", p.preprocess);
  v.section("registration", p.registration);
  v.value("register_scans", p.register_scans);
  v.value("tilt_from_odometry", p.tilt_from_odometry);
  using estimation::RegistrationTarget;
  v.enumeration("registration_target", p.registration_target,
                {{RegistrationTarget::map, "map"}, {RegistrationTarget::scans, "scans"}});
  v.section("metascan", p.metascan);
  v.value("use_mcl", p.use_mcl);
  v.section("mcl", p.mcl);
  v.value("base_height", p.base_height);
  v.section("acceptance", p.acceptance);
  v.section("loops", p.loops);
  v.section("odometry_noise", p.odometry_noise);
  v.value("registration_sigma_translation", p.registration_sigma_translation);
  v.value("registration_sigma_rotation", p.registration_sigma_rotation);
  v.section("graph", p.graph);
  v.value("rebuild_translation", p.rebuild_translation);
  v.value("rebuild_rotation", p.rebuild_rotation);
  v.value("scratch_dir", p.scratch_dir);
}

}  // namespace strata::apps::config
