// KITTI Velodyne folders as a ScanSource: the index is the .bin listing, the poses file and the
// calibration (and times.txt where there is one).

#include <algorithm>
#include <regex>
#include <strata/data/kitti_poses.hpp>
#include <strata/data/kitti_reader.hpp>
#include <strata/data/scan_source.hpp>
#include <system_error>

#include "indexed_source.hpp"

namespace strata::data {
namespace {

namespace fs = std::filesystem;

constexpr double kFramePeriod = 0.1;  // [s]: KITTI's Velodyne turns at 10 Hz

// The one file in `dir` whose name matches `pattern`; nullopt when there is none.
std::optional<fs::path> find_one(const fs::path& dir, const std::regex& pattern,
                                 const std::string& what) {
  std::vector<std::string> names;
  for (const fs::path& p : detail::list_files(dir, ".txt")) {
    if (std::regex_match(p.filename().string(), pattern)) names.push_back(p.filename().string());
  }
  if (names.empty()) return std::nullopt;
  if (names.size() > 1) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw ParseError::in_file(dir.string(), "several " + what + " files (" + list +
                                                "): name the one to use in the options");
  }
  return dir / names.front();
}

fs::path find_poses(const fs::path& dir) {
  static const std::regex kPoses(R"(poses\.txt|\d\d\.txt|poses_.*\.txt)");
  if (auto p = find_one(dir, kPoses, "poses")) return *p;
  // KITTI's own layout: dataset/sequences/NN holds the scans, dataset/poses/NN.txt the poses.
  fs::path seq = fs::absolute(dir).lexically_normal();
  if (seq.filename().empty()) seq = seq.parent_path();
  const fs::path beside =
      seq.parent_path().parent_path() / "poses" / (seq.filename().string() + ".txt");
  std::error_code ec;
  if (fs::is_regular_file(beside, ec)) return beside;
  throw ParseError::in_file(
      dir.string(),
      "no poses file (poses.txt, NN.txt or poses_*.txt here, or " + beside.string() + ")");
}

fs::path find_calib(const fs::path& dir) {
  static const std::regex kCalib(R"(calib\.txt|calib_.*\.txt)");
  if (auto p = find_one(dir, kCalib, "calib")) return *p;
  throw ParseError::in_file(dir.string(), "no calib file (calib.txt or calib_*.txt)");
}

// The KITTI frame number a scan file names (000123.bin: 123), if it names one.
std::optional<std::size_t> frame_number(const fs::path& file) {
  const std::string stem = file.stem().string();
  if (stem.empty() || stem.size() > 9 ||
      !std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(std::stoul(stem));
}

struct Frame {
  std::size_t number;
  fs::path file;
};

// Frame numbers from the names when every name is one (in number order), else the name order.
std::vector<Frame> number_frames(const std::vector<fs::path>& files) {
  std::vector<Frame> frames;
  for (const fs::path& f : files) {
    const auto n = frame_number(f);
    if (!n) break;
    frames.push_back({*n, f});
  }
  if (frames.size() == files.size()) {
    std::stable_sort(frames.begin(), frames.end(),
                     [](const Frame& a, const Frame& b) { return a.number < b.number; });
    return frames;
  }
  frames.clear();
  for (std::size_t i = 0; i < files.size(); ++i) frames.push_back({i, files[i]});
  return frames;
}

}  // namespace

std::unique_ptr<ScanSource> open_kitti_folder(const std::string& dir,
                                              const KittiSourceOptions& options) {
  detail::throw_if_invalid(validate(options.sensor), "open_kitti_folder");
  const fs::path root(dir);
  std::error_code ec;
  const fs::path scan_dir = fs::is_directory(root / "velodyne", ec) ? root / "velodyne" : root;
  const std::vector<fs::path> files = detail::list_files(scan_dir, ".bin");
  if (files.empty()) {
    throw ParseError::in_file(dir, "no .bin scans in this folder or in its velodyne/ folder");
  }
  const fs::path poses_path = options.poses.empty() ? find_poses(root) : fs::path(options.poses);
  const fs::path calib_path = options.calib.empty() ? find_calib(root) : fs::path(options.calib);
  detail::require_file(poses_path, "no such poses file");
  detail::require_file(calib_path, "no such calib file");
  const std::vector<Eigen::Isometry3d> poses = read_kitti_poses(poses_path.string());
  const Eigen::Isometry3d T_cam_velo = read_kitti_velo_to_cam(calib_path.string());

  const std::vector<Frame> frames = number_frames(files);
  const std::size_t needed = frames.back().number + 1;
  const std::string context =
      "scan " + frames.back().file.filename().string() + " is frame " + std::to_string(needed - 1);
  if (poses.size() < needed) {
    throw detail::pose_count_error(poses_path.string(), poses.size(), needed, context);
  }
  const fs::path times_path = calib_path.parent_path() / "times.txt";
  std::vector<double> times;
  if (fs::is_regular_file(times_path, ec)) {
    times = read_kitti_times(times_path.string());
    if (times.size() < needed) {
      throw detail::pose_count_error(times_path.string(), times.size(), needed, context, "stamps");
    }
  }

  std::vector<detail::IndexedScan> scans(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::size_t n = frames[i].number;
    detail::IndexedScan& s = scans[i];
    s.path = frames[i].file;
    s.stamp = times.empty() ? kFramePeriod * static_cast<double>(n) : times[n];
    s.T_odom_base = kitti_velodyne_pose(poses[n], T_cam_velo);
    s.T_world_base_true = s.T_odom_base;  // the poses are KITTI's GPS/INS ground truth
  }
  SourceInfo info;
  info.format = SourceFormat::kitti;
  info.dir = dir;
  info.sensor = options.sensor;
  const KittiLayout layout = options.layout;
  return std::make_unique<detail::IndexedSource>(
      std::move(info), std::move(scans),
      [layout](const std::string& path) { return read_kitti_bin(path, layout); });
}

}  // namespace strata::data
