#include "build_map/build_map_config.hpp"

#include <cmath>
#include <stdexcept>

namespace strata::apps {

const std::vector<std::string>& build_map_outputs() {
  static const std::vector<std::string> names = {
      "map.mls",        "map.ply",   "map_height.png", "map_traversability.png",
      "trajectory.tum", "graph.g2o", "report.html",    "summary.json"};
  return names;
}

void apply_source_profile(const data::SourceInfo& info, config::StackConfig& config,
                          std::vector<std::string>& notes) {
  estimation::MappingPipelineParams& p = config.pipeline;
  const double max_range = std::isfinite(info.sensor.max_range) ? info.sensor.max_range : 1e9;
  p.insert.min_range = p.preprocess.min_range = info.sensor.min_range;
  p.insert.max_range = p.preprocess.max_range = max_range;
  if (info.sensor.range_sigma && *info.sensor.range_sigma > 0.0) {
    p.insert.noise.sigma_range = *info.sensor.range_sigma;
  }
  p.use_mcl = info.base_height.has_value();
  if (info.base_height) p.base_height = *info.base_height;
  if (info.format == data::SourceFormat::threedtk) {
    // 3DTK's .pose files are rough initial estimates of sensor poses, and its scans come from a
    // tilting laser with very uneven density. Measured on the shared three scans with the poses
    // perturbed by 20 cm and 4 degrees (tests/apps/build_map_3dtk_test.cpp): scan-to-map
    // registration lands 5-7 cm and 1.3 degrees from the slam6d reference and does not reach
    // scan 2 from 40 cm off; scan to the latest scans at 0.03 m voxels gives 2.5-3.5 cm, and one
    // round of joint refinement 1.8 cm / 0.1 deg and 0.4 cm / 0.2 deg, from any perturbation.
    // Consecutive guesses can be off by twice the perturbation, hence the wider gates.
    p.registration_target = estimation::RegistrationTarget::scans;
    p.metascan.refinement_rounds = 1;
    p.acceptance.max_translation = 1.0;
    p.acceptance.max_rotation = 15.0 * M_PI / 180.0;
    notes.push_back(
        "3dtk: registration against the latest scans (metascan, 0.03 m voxels), one round of "
        "joint refinement, correction gates 1 m and 15 deg (the .pose files are rough guesses)");
  }
}

namespace {

// Why MCL is off, for summary.json.
std::string mcl_note(const data::SourceInfo* info) {
  if (!info || info->base_height) return "MCL off: by the configuration";
  if (info->format == data::SourceFormat::scan_log) {
    return "MCL off: sensor.yaml records no base_height (a log written before strata recorded "
           "it), so the robot cannot be stood on the map";
  }
  if (info->format == data::SourceFormat::rosbag) {
    return "MCL off: the bag's tf has no base_footprint frame and no --base-height was given, so "
           "the robot cannot be stood on the map";
  }
  return std::string("MCL off: a ") + data::to_string(info->format) +
         " source gives sensor poses only, no robot base on the ground";
}

}  // namespace

config::StackConfig build_map_config(const BuildMapOptions& o, const data::SourceInfo* info,
                                     std::vector<std::string>& notes) {
  config::StackConfig c;
  if (info) apply_source_profile(*info, c, notes);
  if (!o.config.empty()) config::load_config(o.config, c);
  if (o.resolution) c.pipeline.map.resolution = *o.resolution;
  if (o.no_register) c.pipeline.register_scans = false;
  if (o.no_loops) c.pipeline.loops.enabled = false;
  if (!c.pipeline.use_mcl) notes.push_back(mcl_note(info));
  const std::string problem = estimation::validate(c.pipeline);
  if (!problem.empty()) throw std::invalid_argument("invalid configuration: pipeline: " + problem);
  return c;
}

}  // namespace strata::apps
