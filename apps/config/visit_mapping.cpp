#include "visit_mapping.hpp"

namespace strata::apps::config {

void visit(Visitor& v, mapping::MlsParams& p) {
  v.value("resolution", p.resolution);
  v.value("tile_size", p.tile_size);
  v.value("gap", p.gap);
  v.value("vertical_threshold", p.vertical_threshold);
  v.value("max_neighbour_dz", p.max_neighbour_dz);
}

void visit(Visitor& v, mapping::SensorNoise& p) {
  v.value("sigma_range", p.sigma_range);
  v.value("sigma_angle", p.sigma_angle);
}

void visit(Visitor& v, mapping::InsertParams& p) {
  v.value("min_range", p.min_range);
  v.value("max_range", p.max_range);
  v.value("max_abs_coordinate", p.max_abs_coordinate);
  v.section("noise", p.noise);
  // record_delta is not a setting: whoever inserts decides whether it needs the delta.
}

void visit(Visitor& v, mapping::TraversabilityParams& p) {
  v.value("max_slope", p.max_slope);
  v.value("max_roughness", p.max_roughness);
  v.value("max_step", p.max_step);
  v.value("robot_height", p.robot_height);
  v.value("robot_radius", p.robot_radius);
  v.value("kernel_sigma", p.kernel_sigma);
  v.value("iterations", p.iterations);
}

}  // namespace strata::apps::config
