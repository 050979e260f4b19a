#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <strata/robot/scan_pattern.hpp>
#include <strata/sim/simulated_robot.hpp>

namespace strata::sim {
namespace {

double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

std::string at(double x, double y) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", x, y);
  return buf;
}

}  // namespace

std::string validate(const SimRobotParams& p) {
  if (!(p.speed > 0.0)) return "speed must be > 0 m/s";
  if (!(p.turn_rate > 0.0)) return "turn_rate must be > 0 rad/s";
  if (!(p.step > 0.0)) return "step must be > 0 m";
  if (!(p.step_limit > 0.0)) return "step_limit must be > 0 m";
  if (!(p.max_slope > 0.0 && p.max_slope < M_PI / 2)) return "max_slope must be in (0, pi/2) rad";
  if (!(p.wall_slope > 0.0 && p.wall_slope <= M_PI / 2))
    return "wall_slope must be in (0, pi/2] rad";
  if (!(p.goal_tolerance >= 0.0)) return "goal_tolerance must be >= 0 m";
  if (!(p.odometry.translation >= 0.0) || !(p.odometry.yaw_per_metre >= 0.0) ||
      !(p.odometry.yaw_per_turn >= 0.0)) {
    return "odometry noise must be >= 0";
  }
  return {};
}

SimulatedRobot::SimulatedRobot(const RayCaster& world, robot::RobotModel model, double x, double y,
                               double yaw, const SimRobotParams& params, double z_from)
    : world_(&world), model_(std::move(model)), params_(params), rng_(params.seed) {
  const std::string err = validate(params_);
  if (!err.empty()) throw std::invalid_argument("SimulatedRobot: " + err);
  const Eigen::AlignedBox3d& b = world.bounds();
  if (std::isnan(z_from)) {
    // The lowest upward-facing surface under the base: the floor of a room with a ceiling, the
    // road under a bridge. Without one the robot is off the world (caught below).
    const Eigen::Vector3f down(0.0f, 0.0f, -1.0f);
    const Eigen::Vector3f top(static_cast<float>(x), static_cast<float>(y),
                              static_cast<float>(b.max().z() + 1.0));
    z_from = b.max().z() + 1.0;
    float t = 0.0f;
    while (const auto hit = world.cast(top, down, t, static_cast<float>(b.sizes().z() + 2.0))) {
      if (!hit->from_inside(down)) z_from = top.z() - hit->distance + params_.step_limit + 0.01;
      t = hit->distance + 1e-4f;
    }
  }
  const double depth = z_from - b.min().z() + 1.0;
  const std::vector<double> starts(model_.ground_contacts().size(), z_from);
  const TerrainQuery q = rest_on_terrain(world, model_, x, y, yaw, starts, depth);
  if (!q.pose) {
    throw std::invalid_argument(
        "SimulatedRobot: robot at " + at(x, y) +
        (q.inside_geometry ? " is inside geometry: " : " is off the world: ") + q.problem);
  }
  const auto [lo, hi] =
      std::minmax_element(q.pose->contact_heights.begin(), q.pose->contact_heights.end());
  if (*hi - *lo > params_.step_limit + (model_.body().max - model_.body().min).head<2>().norm() *
                                           std::tan(params_.max_slope)) {
    throw std::invalid_argument(
        "SimulatedRobot: robot at " + at(x, y) +
        " does not stand on one surface (ground heights under it range from " +
        std::to_string(*lo) + " to " + std::to_string(*hi) + " m)");
  }
  pose_ = *q.pose;
  // Looking up from the base: a face seen from behind means the base is inside a solid.
  const Eigen::Vector3f up(0.0f, 0.0f, 1.0f);
  const auto above = world.cast(pose_.T_world_base.translation().cast<float>(), up, 0.0f,
                                static_cast<float>(b.sizes().z() + 2.0));
  if (above && above->from_inside(up)) {
    throw std::invalid_argument("SimulatedRobot: robot at " + at(x, y) + " is inside geometry '" +
                                world.object_name(above->object) + "'");
  }
  if (const auto hit = body_collision(pose_.T_world_base, 0.0)) {
    throw std::invalid_argument("SimulatedRobot: robot at " + at(x, y) + " overlaps geometry '" +
                                *hit + "'");
  }
  true_yaw_ = yaw;
  true_x_ = x;
  true_y_ = y;
  T_world_odom_ = Eigen::Translation3d(pose_.T_world_base.translation()) *
                  Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

Eigen::Isometry3d SimulatedRobot::odometry() const {
  // x, y and yaw integrate the commands; height, roll and pitch are measured (an IMU and the
  // wheel geometry), so they come from the true pose relative to the start.
  const Eigen::Matrix3d R_tilt =
      Eigen::AngleAxisd(-true_yaw_, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      pose_.T_world_base.linear();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(odom_yaw_, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_tilt;
  T.translation() = Eigen::Vector3d(
      odom_x_, odom_y_, pose_.T_world_base.translation().z() - T_world_odom_.translation().z());
  return T;
}

std::vector<double> SimulatedRobot::contact_starts() const {
  std::vector<double> z = pose_.contact_heights;
  for (double& h : z) h += params_.step_limit + 0.01;
  return z;
}

std::optional<std::string> SimulatedRobot::body_collision(const Eigen::Isometry3d& T,
                                                          double distance) const {
  const robot::BodyBox& body = model_.body();
  const double z_lo = model_.ground_z() + params_.step_limit + 0.01, z_hi = body.max.z();
  const float cos_wall = static_cast<float>(std::cos(params_.wall_slope));
  struct Probe {
    Eigen::Vector3d dir;
    double reach;
  };
  std::vector<Probe> probes;
  if (distance >= 0.0) probes.push_back({Eigen::Vector3d::UnitX(), body.max.x() + distance});
  if (distance <= 0.0) probes.push_back({-Eigen::Vector3d::UnitX(), -body.min.x() - distance});
  if (distance == 0.0) {
    probes.push_back({Eigen::Vector3d::UnitY(), body.max.y()});
    probes.push_back({-Eigen::Vector3d::UnitY(), -body.min.y()});
  }
  for (const Probe& p : probes) {
    const Eigen::Vector3f dir = (T.linear() * p.dir).cast<float>();
    for (int iz = 0; iz < 3; ++iz) {
      const double z = z_lo + (z_hi - z_lo) * iz / 2.0;
      for (int k = 0; k < 5; ++k) {
        // Spread the probes across the body face perpendicular to the probe direction.
        const double f = -1.0 + 0.5 * k;  // -1 .. 1
        Eigen::Vector3d o(0.0, 0.0, z);
        if (p.dir.x() != 0.0)
          o.y() = 0.5 * (body.min.y() + body.max.y()) + 0.49 * f * (body.max.y() - body.min.y());
        else
          o.x() = 0.5 * (body.min.x() + body.max.x()) + 0.49 * f * (body.max.x() - body.min.x());
        const Eigen::Vector3f origin = (T * o).cast<float>();
        const auto hit = world_->cast(origin, dir, 0.0f, static_cast<float>(p.reach));
        if (hit && (hit->from_inside(dir) || std::abs(hit->normal.z()) < cos_wall)) {
          return world_->object_name(hit->object);
        }
      }
    }
  }
  return std::nullopt;
}

robot::RobotScan SimulatedRobot::take_scan(const data::TiltScanPattern& pattern) {
  const std::vector<robot::LineCommand> lines =
      robot::scan_lines(robot::scan_pattern_for(model_.laser(), pattern), model_);
  LidarParams lp = params_.lidar;
  lp.seed = params_.lidar.seed * 1000003u + scans_++;
  robot::RobotScan out;
  out.scan = simulate_scan(*world_, model_, lines, pose_.T_world_base, lp);
  time_ += static_cast<double>(lines.size()) / model_.laser().update_rate;
  motion_.reset();  // scanning is standing still
  out.T_odom_base = odometry();
  out.T_base_sensor = model_.T_base_sensor();
  out.scan.T_world_sensor = out.T_odom_base * out.T_base_sensor;
  out.scan.stamp = time_;
  return out;
}

std::optional<SimulatedRobot::Stop> SimulatedRobot::turn_in_place(double turn, double e_turn) {
  const double new_true_yaw = wrap_angle(true_yaw_ + turn * (1.0 + e_turn));
  // Each wheel is looked for from the ground plane the robot stands on, at the wheel's new
  // place: on a ramp a turn carries a wheel up or down the slope (a 90-degree turn on 20 degrees
  // moves the Pioneer's by 0.12 m), which is no step.
  const Eigen::Vector3d foot = pose_.T_world_base * Eigen::Vector3d(0.0, 0.0, model_.ground_z());
  const Eigen::Vector3d normal = pose_.T_world_base.linear().col(2);
  const double c = std::cos(new_true_yaw), s = std::sin(new_true_yaw);
  std::vector<double> starts;
  for (const Eigen::Vector3d& w : model_.ground_contacts()) {
    const double dx = true_x_ + c * w.x() - s * w.y() - foot.x();
    const double dy = true_y_ + s * w.x() + c * w.y() - foot.y();
    const double z = foot.z() - (normal.x() * dx + normal.y() * dy) / normal.z();
    starts.push_back(z + params_.step_limit + 0.01);
  }
  const TerrainQuery q = rest_on_terrain(*world_, model_, true_x_, true_y_, new_true_yaw, starts,
                                         2.0 * params_.step_limit + 0.02);
  if (!q.pose) {
    return Stop{q.inside_geometry ? robot::StopReason::collision : robot::StopReason::fall,
                "turning: " + q.problem};
  }
  if (const auto hit = body_collision(q.pose->T_world_base, 0.0)) {
    return Stop{robot::StopReason::collision, "turning: body meets '" + *hit + "'"};
  }
  pose_ = *q.pose;
  true_yaw_ = new_true_yaw;
  odom_yaw_ = wrap_angle(odom_yaw_ + turn);
  return std::nullopt;
}

std::optional<SimulatedRobot::Stop> SimulatedRobot::drive_step(double ds, double e_dist,
                                                               double e_yaw_rate) {
  const double ds_true = ds * (1.0 + e_dist);
  const double yaw_next = wrap_angle(true_yaw_ + e_yaw_rate * ds_true);
  if (const auto hit = body_collision(pose_.T_world_base, ds_true)) {
    return Stop{robot::StopReason::collision, "body meets '" + *hit + "'"};
  }
  // Along the ground: the horizontal advance shrinks with the pitch.
  const double horizontal = pose_.T_world_base.linear().col(0).head<2>().norm();
  const double nx = true_x_ + ds_true * horizontal * std::cos(yaw_next);
  const double ny = true_y_ + ds_true * horizontal * std::sin(yaw_next);
  const TerrainQuery q = rest_on_terrain(*world_, model_, nx, ny, yaw_next, contact_starts(),
                                         2.0 * params_.step_limit + 0.02);
  if (!q.pose && q.inside_geometry) {
    return Stop{robot::StopReason::collision, "edge higher than the step limit: " + q.problem};
  }
  if (!q.pose) {
    return Stop{robot::StopReason::fall,
                "drop of more than " + std::to_string(params_.step_limit) + " m: " + q.problem};
  }
  for (std::size_t i = 0; i < q.pose->contact_heights.size(); ++i) {
    if (q.pose->contact_heights[i] - pose_.contact_heights[i] > params_.step_limit) {
      return Stop{robot::StopReason::collision, "contact " + std::to_string(i) + " at " +
                                                    at(nx, ny) +
                                                    ": edge higher than the step limit"};
    }
  }
  if (q.pose->slope > params_.max_slope) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "ground at %s slopes %.1f deg (limit %.1f deg)",
                  at(nx, ny).c_str(), q.pose->slope * 180.0 / M_PI,
                  params_.max_slope * 180.0 / M_PI);
    return Stop{robot::StopReason::too_steep, buf};
  }
  pose_ = *q.pose;
  true_yaw_ = yaw_next;
  true_x_ = nx;
  true_y_ = ny;
  odom_x_ += ds * horizontal * std::cos(odom_yaw_);
  odom_y_ += ds * horizontal * std::sin(odom_yaw_);
  return std::nullopt;
}

SimulatedRobot::Drift SimulatedRobot::draw_drift() {
  if (params_.odometry.persistent && persistent_drift_) return *persistent_drift_;
  // Always three draws in this order, so that a seed gives the same drift to a segment and to a
  // velocity-controlled motion.
  std::normal_distribution<double> normal(0.0, 1.0);
  Drift d;
  d.e_dist = params_.odometry.translation * normal(rng_);
  d.e_yaw_rate = params_.odometry.yaw_per_metre * normal(rng_);
  d.e_turn = params_.odometry.yaw_per_turn * normal(rng_);
  if (params_.odometry.persistent) persistent_drift_ = d;
  return d;
}

robot::FollowResult SimulatedRobot::follow_segment(const Eigen::Vector2d& goal,
                                                   robot::Direction direction) {
  const Eigen::Vector2d delta = goal - Eigen::Vector2d(odom_x_, odom_y_);
  const double length = delta.norm();
  double travelled = 0.0;
  auto finish = [&](robot::StopReason reason, std::string detail) {
    robot::FollowResult r;
    r.reason = reason;
    r.distance = travelled;
    r.progress = length > 0.0 ? std::min(1.0, travelled / length) : 1.0;
    r.T_odom_base = odometry();
    r.detail = std::move(detail);
    return r;
  };
  motion_.reset();  // a segment starts and ends at a standstill
  if (length <= params_.goal_tolerance) return finish(robot::StopReason::reached, "already there");

  const Drift drift = draw_drift();
  const bool backward = direction == robot::Direction::backward;
  const double facing = std::atan2(delta.y(), delta.x()) + (backward ? M_PI : 0.0);
  const double turn = wrap_angle(facing - odom_yaw_);
  if (std::abs(turn) > 1e-12) {
    if (const auto stop = turn_in_place(turn, drift.e_turn))
      return finish(stop->reason, stop->detail);
    time_ += std::abs(turn) / params_.turn_rate;
  }
  while (travelled < length - params_.goal_tolerance) {
    const double ds = std::min(params_.step, length - travelled);
    if (const auto stop = drive_step(backward ? -ds : ds, drift.e_dist, drift.e_yaw_rate))
      return finish(stop->reason, stop->detail);
    travelled += ds;
    time_ += ds / params_.speed;
  }
  return finish(robot::StopReason::reached, "");
}

std::optional<robot::FollowResult> SimulatedRobot::step_velocity(double v, double w, double dt) {
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw std::invalid_argument("SimulatedRobot::step_velocity: dt must be finite and > 0 s, not " +
                                std::to_string(dt));
  }
  if (!std::isfinite(v) || !std::isfinite(w)) {
    throw std::invalid_argument("SimulatedRobot::step_velocity: velocities must be finite");
  }
  v = std::clamp(v, -params_.speed, params_.speed);
  w = std::clamp(w, -params_.turn_rate, params_.turn_rate);
  // Time passes at the commanded pace whether or not the robot gets anywhere.
  time_ += dt;
  if (v == 0.0 && w == 0.0) {
    motion_.reset();
    return std::nullopt;
  }
  if (!motion_) motion_ = draw_drift();
  const double length = std::abs(v) * dt;
  double travelled = 0.0;
  auto stopped = [&](const Stop& stop) {
    motion_.reset();
    robot::FollowResult r;
    r.reason = stop.reason;
    r.distance = travelled;
    r.progress = length > 0.0 ? std::min(1.0, travelled / length) : 0.0;
    r.T_odom_base = odometry();
    r.detail = stop.detail;
    return r;
  };
  if (w != 0.0) {
    if (const auto stop = turn_in_place(w * dt, motion_->e_turn)) return stopped(*stop);
  }
  while (travelled < length) {
    // The last step may be shorter; a remainder below a nanometre is rounding.
    const double ds = std::min(params_.step, length - travelled);
    if (ds < 1e-9) break;
    if (const auto stop = drive_step(v < 0.0 ? -ds : ds, motion_->e_dist, motion_->e_yaw_rate))
      return stopped(*stop);
    travelled += ds;
  }
  return std::nullopt;
}

}  // namespace strata::sim
