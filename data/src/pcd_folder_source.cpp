// A folder of PCD files with a TUM trajectory as a ScanSource: the index is the sorted .pcd
// listing and the trajectory, one pose per scan in the same order.

#include <strata/data/pcd_io.hpp>
#include <strata/data/scan_source.hpp>
#include <strata/data/trajectory.hpp>

#include "indexed_source.hpp"

namespace strata::data {

std::unique_ptr<ScanSource> open_pcd_folder(const std::string& dir,
                                            const std::string& trajectory_tum,
                                            const PcdFolderSourceOptions& options) {
  detail::throw_if_invalid(validate(options), "open_pcd_folder");
  const std::vector<std::filesystem::path> files = detail::list_files(dir, ".pcd");
  if (files.empty()) throw ParseError::in_file(dir, "no .pcd files in this folder");
  detail::require_file(trajectory_tum, "no such trajectory file");
  const Trajectory trajectory = read_tum(trajectory_tum);
  if (trajectory.poses.size() != files.size()) {
    const std::size_t k = std::min(trajectory.poses.size(), files.size());
    const std::string context =
        k < files.size() ? "no pose for " + files[k].filename().string() + " and later scans"
                         : "one pose per .pcd file in " + dir;
    throw detail::pose_count_error(trajectory_tum, trajectory.poses.size(), files.size(), context);
  }
  std::vector<detail::IndexedScan> scans(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    detail::IndexedScan& s = scans[i];
    s.path = files[i];
    s.stamp = trajectory.poses[i].stamp;
    s.T_odom_base = trajectory.poses[i].T_world_body();
    if (options.T_base_sensor) s.T_base_sensor = *options.T_base_sensor;
  }
  SourceInfo info;
  info.format = SourceFormat::pcd_folder;
  info.dir = dir;
  info.sensor = options.sensor;
  return std::make_unique<detail::IndexedSource>(
      std::move(info), std::move(scans),
      [](const std::string& path) { return read_pcd(path).points; });
}

}  // namespace strata::data
