// strata register: register a source cloud to a target cloud (PCD, VTK POLYDATA ASCII, KITTI
// .bin, 3DTK .3d) and print the transform, fitness, inlier ratio, time and verdict as JSON.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <strata/data/kitti_reader.hpp>
#include <strata/data/pcd_io.hpp>
#include <strata/data/threedtk_reader.hpp>
#include <strata/data/vtk_reader.hpp>
#include <strata/estimation/preprocess.hpp>
#include <strata/estimation/register_scans.hpp>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"

namespace strata::apps {
namespace {

struct RegisterOptions {
  std::string source, target;
  std::string init;  // x,y,z,roll,pitch,yaw [m, rad]
  std::string method = "icp";
  double voxel = 0.25;
  double min_range = -1.0;  // < 0: the format's default (3DTK: 0.48 m, else 0)
  double max_range = -1.0;  // < 0: the format's default (3DTK: 32.26 m, else none)
};

bool is_3dtk(const std::string& path) { return std::filesystem::path(path).extension() == ".3d"; }

// The reader follows the extension.
std::vector<Eigen::Vector3f> read_cloud(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".pcd") return data::read_pcd(path).points;
  if (ext == ".vtk") return data::read_vtk_points(path);
  if (ext == ".bin") return data::read_kitti_bin(path);
  if (ext == ".3d") return data::read_3dtk_points(path);
  throw std::invalid_argument("register: unknown cloud format '" + ext + "' of " + path +
                              " (expected .pcd, .vtk, .bin or .3d)");
}

// "x,y,z,roll,pitch,yaw" [m, rad] -> T = Translation * Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d parse_init(const std::string& text) {
  const std::string usage =
      "--init must be x,y,z,roll,pitch,yaw in metres and radians, got '" + text + "'";
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    std::size_t used = 0;
    double d = 0.0;
    try {
      d = std::stod(part, &used);
    } catch (const std::exception&) {
      throw std::invalid_argument(usage);
    }
    if (used != part.size() || !std::isfinite(d)) throw std::invalid_argument(usage);
    v.push_back(d);
  }
  if (v.size() != 6) throw std::invalid_argument(usage);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return T;
}

std::vector<Eigen::Vector3f> prepare(const std::string& path, const RegisterOptions& o) {
  estimation::PreprocessParams p;
  p.voxel_size = o.voxel;
  if (is_3dtk(path)) {  // 3DTK's own display limits; ~32.76 m readings are no-returns
    p.min_range = data::kThreeDtkMinRange;
    p.max_range = data::kThreeDtkMaxRange - 0.5;
  }
  if (o.min_range >= 0.0) p.min_range = o.min_range;
  if (o.max_range >= 0.0) p.max_range = o.max_range;
  return estimation::preprocess(read_cloud(path), p).points;
}

nlohmann::ordered_json matrix_json(const Eigen::Matrix4d& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

void run_register(const RegisterOptions& o) {
  estimation::RegistrationParams params;
  if (o.method == "icp") {
    params.coarse.method = estimation::CoarseMethod::icp;
  } else if (o.method == "gicp") {
    params.coarse.method = estimation::CoarseMethod::gicp;
  } else {
    throw std::invalid_argument("--method must be 'icp' or 'gicp', got '" + o.method + "'");
  }
  const Eigen::Isometry3d T_init =
      o.init.empty() ? Eigen::Isometry3d::Identity() : parse_init(o.init);
  const auto t_read = std::chrono::steady_clock::now();
  const auto source = prepare(o.source, o);
  const auto target = prepare(o.target, o);
  for (const auto& [cloud, path] : {std::pair{&source, &o.source}, std::pair{&target, &o.target}}) {
    if (cloud->empty())
      throw std::invalid_argument(*path + ": no finite point within the range limits");
  }
  const auto t_reg = std::chrono::steady_clock::now();
  const estimation::RegistrationResult r =
      estimation::register_scans(source, target, T_init, params);
  const auto t_done = std::chrono::steady_clock::now();
  // Bad input is not a negative answer (exit 3): one line, exit 1.
  if (r.failure == estimation::RegistrationFailure::invalid_input)
    throw std::invalid_argument("register: " + r.reason);

  const Eigen::Isometry3d& T = r.T_target_source;
  // roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll), the convention of --init.
  const Eigen::Matrix3d& R = T.linear();
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  nlohmann::ordered_json j = {
      {"source", o.source},
      {"target", o.target},
      {"method", o.method},
      {"status", estimation::to_string(r.status)},
      {"failure", estimation::to_string(r.failure)},
      {"reason", r.reason},
      {"T_target_source", matrix_json(T.matrix())},
      {"translation_m", {T.translation().x(), T.translation().y(), T.translation().z()}},
      {"rpy_rad", {roll, pitch, yaw}},
      {"fitness_m2", r.fitness},
      {"inlier_ratio", r.inlier_ratio},
      {"final_cost", r.final_cost},
      {"iterations", r.iterations},
      {"coarse_iterations", r.coarse_iterations},
      {"source_points", source.size()},
      {"target_points", target.size()},
      {"voxel_m", o.voxel},
      {"read_s", std::chrono::duration<double>(t_reg - t_read).count()},
      {"time_s", std::chrono::duration<double>(t_done - t_reg).count()},
  };
  std::cout << j.dump(2) << "\n";
  if (!r.ok()) exit_code() = 3;  // ran, but the answer is "failed"
}

}  // namespace

void add_register(CLI::App& app) {
  auto o = std::make_shared<RegisterOptions>();
  CLI::App* cmd = app.add_subcommand(
      "register", "Register a source cloud to a target cloud (.pcd, .vtk, .bin, .3d); JSON out");
  cmd->add_option("--source", o->source, "Cloud to move")->required()->check(CLI::ExistingFile);
  cmd->add_option("--target", o->target, "Reference cloud")->required()->check(CLI::ExistingFile);
  cmd->add_option("--init", o->init,
                  "Initial T_target_source as x,y,z,roll,pitch,yaw [m, rad] (default identity)");
  cmd->add_option("--method", o->method, "Coarse stage: icp or gicp")->capture_default_str();
  cmd->add_option("--voxel", o->voxel, "Voxel downsampling of both clouds [m]")
      ->capture_default_str();
  cmd->add_option("--min-range", o->min_range, "Drop closer points [m] (3DTK default 0.48)")
      ->check(non_negative_number());
  cmd->add_option("--max-range", o->max_range,
                  "Drop points this far or farther [m] (3DTK default 32.26)")
      ->check(positive_number());
  cmd->callback([o] { run_register(*o); });
}

}  // namespace strata::apps
