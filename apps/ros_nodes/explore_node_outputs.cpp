#include "ros_nodes/explore_node_outputs.hpp"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>
#include <strata/data/atomic_file.hpp>
#include <strata/data/trajectory.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_file.hpp>

#include "explore/explore_outputs.hpp"

namespace strata::apps {

const std::vector<std::string>& explore_node_outputs() {
  static const std::vector<std::string> names{"map.mls", "map.ply", "trajectory.tum",
                                              "summary.json"};
  return names;
}

std::string save_map_now(const exploration::Explorer& explorer, const std::string& dir) {
  std::filesystem::create_directories(dir);
  mapping::MlsMap map = explorer.pipeline().map();
  map.shrink_to_fit();
  const std::string path = (std::filesystem::path(dir) / "map.mls").string();
  mapping::save_map(path, map);
  return path;
}

void write_explore_node_outputs(const std::string& dir, const exploration::Explorer& explorer,
                                const exploration::ExplorationResult& r,
                                const config::StackConfig& config,
                                const std::vector<double>& scan_stamps) {
  const std::filesystem::path out(dir);
  save_map_now(explorer, dir);
  mapping::export_ply(explorer.pipeline().map(), (out / "map.ply").string());
  data::Trajectory estimate;
  const std::vector<Eigen::Isometry3d> poses = explorer.pipeline().trajectory();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const double stamp = k < scan_stamps.size() ? scan_stamps[k] : static_cast<double>(k);
    estimate.poses.push_back(data::StampedPose::from(stamp, poses[k]));
  }
  data::write_tum((out / "trajectory.tum").string(), estimate);
  data::write_file_atomically(
      (out / "summary.json").string(),
      result_summary_json(r, explorer.pipeline().map().patch_count(), config));
}

}  // namespace strata::apps
