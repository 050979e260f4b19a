// 3DTK folders as a ScanSource: the index is the scanNNN.3d listing and one pose file per scan.

#include <strata/data/scan_source.hpp>
#include <strata/data/threedtk_reader.hpp>
#include <system_error>

#include "indexed_source.hpp"

namespace strata::data {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d read_pose(const fs::path& path, ThreeDtkPoseSource source) {
  detail::require_file(path, "missing: every scanNNN.3d needs this pose file");
  return source == ThreeDtkPoseSource::initial_pose ? read_3dtk_pose(path.string())
                                                    : read_3dtk_last_frame(path.string());
}

}  // namespace

std::unique_ptr<ScanSource> open_3dtk_folder(const std::string& dir,
                                             const ThreeDtkSourceOptions& options) {
  detail::throw_if_invalid(validate(options.sensor), "open_3dtk_folder");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ParseError::in_file(dir, "no such folder");
  const std::vector<int> indices = list_3dtk_scans(dir);
  if (indices.empty()) throw ParseError::in_file(dir, "no scanNNN.3d files in this folder");

  const bool frames = options.poses == ThreeDtkPoseSource::last_frame;
  const fs::path pose_dir =
      frames && !options.frames_dir.empty() ? fs::path(options.frames_dir) : fs::path(dir);
  std::vector<detail::IndexedScan> scans(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const int n = indices[i];
    detail::IndexedScan& s = scans[i];
    s.path = fs::path(dir) / threedtk_file_name(n, "3d");
    s.stamp = static_cast<double>(n);  // 3DTK scans carry no time; order is all there is
    s.T_odom_base =
        read_pose(pose_dir / threedtk_file_name(n, frames ? "frames" : "pose"), options.poses);
  }
  SourceInfo info;
  info.format = SourceFormat::threedtk;
  info.dir = dir;
  info.sensor = options.sensor;
  return std::make_unique<detail::IndexedSource>(std::move(info), std::move(scans),
                                                 read_3dtk_points);
}

}  // namespace strata::data
