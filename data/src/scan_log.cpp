#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/pcd_io.hpp>
#include <strata/data/scan_log.hpp>

#include "indexed_source.hpp"
#include "scan_log_index.hpp"

namespace strata::data {
namespace {

namespace fs = std::filesystem;

constexpr int kLogVersion = 1;

std::string scan_name(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06zu.pcd", i);
  return buf;
}

std::vector<double> to_row_major(const Eigen::Isometry3d& T) {
  std::vector<double> v;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) v.push_back(T.matrix()(r, c));
  }
  return v;
}

Eigen::Isometry3d from_row_major(const YAML::Node& n, const std::string& file) {
  if (!n.IsSequence() || n.size() != 12) {
    throw ParseError::in_file(file, "T_base_sensor needs 12 numbers (3 x 4, row-major)");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c)
      T.matrix()(r, c) = n[static_cast<std::size_t>(4 * r + c)].as<double>();
  }
  if (!(T.linear() * T.linear().transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-6)) {
    throw ParseError::in_file(file, "T_base_sensor rotation is not orthonormal");
  }
  return T;
}

// The PCD files of an earlier log in `dir`, so that a shorter log leaves none behind.
void remove_pcd_files(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".pcd") fs::remove(e.path());
  }
}

}  // namespace

void add_scan(ScanLog& log, std::vector<Eigen::Vector3f> points, double stamp,
              const Eigen::Isometry3d& T_odom_base, const Eigen::Isometry3d& T_base_sensor,
              const std::optional<Eigen::Isometry3d>& T_world_base_true) {
  const std::size_t i = log.scans.size();
  if (i == 0) {
    log.sensor.T_base_sensor = {T_base_sensor};
  } else if (log.sensor.T_base_sensor.size() == 1 &&
             !log.sensor.T_base_sensor.front().isApprox(T_base_sensor, 0.0)) {
    log.sensor.T_base_sensor.assign(i, log.sensor.T_base_sensor.front());
    log.sensor.T_base_sensor.push_back(T_base_sensor);
  } else if (log.sensor.T_base_sensor.size() > 1) {
    log.sensor.T_base_sensor.push_back(T_base_sensor);
  }
  log.odometry.poses.push_back(StampedPose::from(stamp, T_odom_base));
  if (T_world_base_true) {
    if (!log.ground_truth) log.ground_truth.emplace();
    log.ground_truth->poses.push_back(StampedPose::from(stamp, *T_world_base_true));
  }
  Scan s;
  s.points = std::move(points);
  s.stamp = stamp;
  s.T_world_sensor = log.odometry.poses.back().T_world_body() * log.T_base_sensor(i);
  log.scans.push_back(std::move(s));
}

void add_line(ScanLog& log, std::vector<Eigen::Vector3f> points, double stamp,
              const Eigen::Isometry3d& T_odom_base) {
  log.lines.push_back({std::move(points), stamp, T_odom_base});
}

void write_scan_log(const std::string& dir, const ScanLog& log) {
  const std::size_t n = log.scans.size();
  if (log.odometry.poses.size() != n) {
    throw std::invalid_argument("write_scan_log: " + std::to_string(n) + " scans but " +
                                std::to_string(log.odometry.poses.size()) + " odometry poses");
  }
  if (log.ground_truth && log.ground_truth->poses.size() != n) {
    throw std::invalid_argument("write_scan_log: " + std::to_string(n) + " scans but " +
                                std::to_string(log.ground_truth->poses.size()) +
                                " ground-truth poses");
  }
  const std::size_t nt = log.sensor.T_base_sensor.size();
  if (nt != 1 && nt != n) {
    throw std::invalid_argument(
        "write_scan_log: T_base_sensor must be one transform or one per scan, got " +
        std::to_string(nt) + " for " + std::to_string(n) + " scans");
  }
  const fs::path root(dir);
  fs::create_directories(root / "scans");
  remove_pcd_files(root / "scans");
  for (std::size_t i = 0; i < n; ++i) {
    write_pcd((root / "scans" / scan_name(i)).string(), log.scans[i].points, PcdEncoding::binary);
  }
  // Localization lines: written last but for sensor.yaml; none leaves neither folder nor file.
  if (fs::is_directory(root / "lines")) remove_pcd_files(root / "lines");
  if (log.lines.empty()) {
    fs::remove(root / "lines.tum");
  } else {
    fs::create_directories(root / "lines");
    Trajectory poses;
    for (std::size_t k = 0; k < log.lines.size(); ++k) {
      write_pcd((root / "lines" / scan_name(k)).string(), log.lines[k].points, PcdEncoding::binary);
      poses.poses.push_back(StampedPose::from(log.lines[k].stamp, log.lines[k].T_odom_base));
    }
    write_tum((root / "lines.tum").string(), poses);
  }
  write_tum((root / "odometry.tum").string(), log.odometry);
  if (log.ground_truth) {
    write_tum((root / "ground_truth.tum").string(), *log.ground_truth);
  } else {
    fs::remove(root / "ground_truth.tum");
  }
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap;
  y << YAML::Key << "format" << YAML::Value << "strata_scan_log";
  y << YAML::Key << "version" << YAML::Value << kLogVersion;
  y << YAML::Key << "robot" << YAML::Value << log.sensor.robot;
  y << YAML::Key << "scan_count" << YAML::Value << n;
  y << YAML::Key << "range_sigma" << YAML::Value << log.sensor.range_sigma;
  y << YAML::Key << "min_range" << YAML::Value << log.sensor.min_range;
  y << YAML::Key << "max_range" << YAML::Value << log.sensor.max_range;
  if (nt == 1) {
    y << YAML::Key << "T_base_sensor" << YAML::Value << YAML::Flow
      << to_row_major(log.sensor.T_base_sensor[0]);
  } else {
    y << YAML::Key << "T_base_sensor_per_scan" << YAML::Value << YAML::BeginSeq;
    for (const auto& T : log.sensor.T_base_sensor) y << YAML::Flow << to_row_major(T);
    y << YAML::EndSeq;
  }
  if (log.sensor.base_height) {
    y << YAML::Key << "base_height" << YAML::Value << *log.sensor.base_height;
  }
  y << YAML::EndMap;
  write_file_atomically((root / "sensor.yaml").string(), std::string(y.c_str()) + "\n");
}

namespace detail {

std::string scan_log_scan_path(const std::string& dir, std::size_t i) {
  return (fs::path(dir) / "scans" / scan_name(i)).string();
}

std::string scan_log_line_path(const std::string& dir, std::size_t k) {
  return (fs::path(dir) / "lines" / scan_name(k)).string();
}

ScanLogIndex read_scan_log_index(const std::string& dir) {
  const fs::path root(dir);
  if (!fs::is_directory(root)) throw ParseError::in_file(dir, "not a scan log folder");
  const std::string yaml_path = (root / "sensor.yaml").string();
  require_file(yaml_path, "missing: not a strata scan log folder");
  ScanLogIndex index;
  ScanLogSensor& sensor = index.sensor;
  std::size_t& count = index.scan_count;
  try {
    const YAML::Node y = YAML::Load(read_file(yaml_path));
    if (!y.IsMap() || !y["format"] || y["format"].as<std::string>() != "strata_scan_log") {
      throw ParseError::in_file(yaml_path,
                                "not a strata scan log (format: strata_scan_log missing)");
    }
    if (y["version"].as<int>() != kLogVersion) {
      throw ParseError::in_file(yaml_path, "unsupported version " + y["version"].as<std::string>());
    }
    count = y["scan_count"].as<std::size_t>();
    sensor.robot = y["robot"] ? y["robot"].as<std::string>() : "";
    sensor.range_sigma = y["range_sigma"].as<double>();
    sensor.min_range = y["min_range"].as<double>();
    sensor.max_range = y["max_range"].as<double>();
    sensor.T_base_sensor.clear();
    if (y["T_base_sensor"]) {
      sensor.T_base_sensor.push_back(from_row_major(y["T_base_sensor"], yaml_path));
    } else if (y["T_base_sensor_per_scan"]) {
      for (const YAML::Node& t : y["T_base_sensor_per_scan"])
        sensor.T_base_sensor.push_back(from_row_major(t, yaml_path));
      if (sensor.T_base_sensor.size() != count) {
        throw ParseError::in_file(
            yaml_path, "T_base_sensor_per_scan has " + std::to_string(sensor.T_base_sensor.size()) +
                           " entries for " + std::to_string(count) + " scans");
      }
    } else {
      throw ParseError::in_file(yaml_path, "no T_base_sensor");
    }
    if (y["base_height"]) {
      sensor.base_height = y["base_height"].as<double>();
      if (!std::isfinite(*sensor.base_height)) {
        throw ParseError::in_file(yaml_path, "base_height is not finite");
      }
    }
  } catch (const YAML::Exception& e) {
    if (e.mark.line < 0) throw ParseError::in_file(yaml_path, e.msg);
    throw ParseError::at_line(yaml_path, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
  const std::string odometry_path = (root / "odometry.tum").string();
  require_file(odometry_path, "missing: a scan log needs its odometry");
  index.odometry = read_tum(odometry_path);
  if (index.odometry.poses.size() != count) {
    throw pose_count_error(odometry_path, index.odometry.poses.size(), count,
                           "scan_count in sensor.yaml");
  }
  const std::string truth_path = (root / "ground_truth.tum").string();
  if (fs::exists(truth_path)) {
    index.ground_truth = read_tum(truth_path);
    if (index.ground_truth->poses.size() != count) {
      throw pose_count_error(truth_path, index.ground_truth->poses.size(), count,
                             "scan_count in sensor.yaml");
    }
  }
  const std::string lines_path = (root / "lines.tum").string();
  if (fs::exists(lines_path)) index.lines = read_tum(lines_path);
  return index;
}

}  // namespace detail

ScanLog read_scan_log(const std::string& dir) {
  detail::ScanLogIndex index = detail::read_scan_log_index(dir);
  const fs::path root(dir);
  const std::size_t count = index.scan_count;
  std::size_t files = 0;
  if (fs::is_directory(root / "scans")) {
    for (const auto& e : fs::directory_iterator(root / "scans"))
      files += e.path().extension() == ".pcd";
  }
  if (files != count) {
    throw ParseError::in_file((root / "scans").string(), std::to_string(files) + " PCD files for " +
                                                             std::to_string(count) + " scans");
  }
  ScanLog log;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string p = detail::scan_log_scan_path(dir, i);
    if (!fs::exists(p)) throw ParseError::in_file(p, "missing scan");
    Scan s;
    s.points = read_pcd(p).points;
    s.stamp = index.odometry.poses[i].stamp;
    s.T_world_sensor = index.odometry.poses[i].T_world_body() * index.T_base_sensor(i);
    log.scans.push_back(std::move(s));
  }
  if (index.lines) {
    for (std::size_t k = 0; k < index.lines->poses.size(); ++k) {
      const std::string p = detail::scan_log_line_path(dir, k);
      if (!fs::exists(p)) throw ParseError::in_file(p, "missing line (lines.tum lists it)");
      log.lines.push_back(
          {read_pcd(p).points, index.lines->poses[k].stamp, index.lines->poses[k].T_world_body()});
    }
  }
  log.odometry = std::move(index.odometry);
  log.ground_truth = std::move(index.ground_truth);
  log.sensor = std::move(index.sensor);
  return log;
}

}  // namespace strata::data
