#pragma once
/// @file A simulated robot in a world, behind the same interface as a real one.

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <strata/robot/robot.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/ray_caster.hpp>
#include <strata/sim/terrain.hpp>
#include <string>

namespace strata::sim {

/// Odometry drift, drawn once per path segment (or, under velocity control, once per motion from a
/// standstill; SimulatedRobot::step_velocity): the distance driven is misjudged by a relative
/// error and the heading drifts at a constant rate, so that over a straight segment of length d
/// the distance error has standard deviation `translation` * d and the heading error
/// `yaw_per_metre` * d.
struct OdometryNoise {
  double translation = 0.02;                  ///< Relative distance error (std dev) [m/m].
  double yaw_per_metre = 1.0 * M_PI / 180.0;  ///< Heading drift (std dev) [rad/m].
  double yaw_per_turn = 0.0;                  ///< Relative error of in-place turns [rad/rad].
  /// false: each motion (a segment, or a velocity-controlled motion from standstill) draws its
  /// own errors, as wheel slip would; a robot that stops often then averages its drift out.
  /// true: the errors are drawn once and every motion of the run carries them, as a wrong
  /// wheel radius or wheel base would: heading drift that stopping does not reset.
  bool persistent = false;
};

struct SimRobotParams {
  double speed = 0.3;                       ///< Driving speed [m/s].
  double turn_rate = 0.6;                   ///< In-place turning rate [rad/s].
  double step = 0.05;                       ///< Simulation step along the path [m].
  double step_limit = 0.10;                 ///< Highest edge a wheel drives over [m].
  double max_slope = 25.0 * M_PI / 180.0;   ///< Steepest ground the robot climbs [rad].
  double wall_slope = 60.0 * M_PI / 180.0;  ///< Surfaces steeper than this stop the body [rad].
  double goal_tolerance = 1e-3;             ///< Distance counted as arrived [m].
  OdometryNoise odometry;
  LidarParams lidar;       ///< Laser noise and its seed.
  std::uint64_t seed = 1;  ///< Odometry noise stream.
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const SimRobotParams& params);

/// A ground robot driving in a world. It turns in place towards a goal and drives straight at
/// `speed` in steps of `step`, resting on the terrain under its contacts after each step, and it
/// stops on a fall, a body collision or too steep ground. Odometry integrates the commanded
/// motion; the true motion differs by OdometryNoise. The world must outlive the robot.
class SimulatedRobot final : public robot::Robot {
 public:
  /// Places the robot at (x, y) with heading `yaw` [rad] on the highest surface below `z_from`
  /// (world z [m]; default: the lowest upward-facing surface under (x, y), i.e. the floor of a
  /// room with a ceiling or the road under a bridge). The odometry frame starts at this pose.
  /// @throws std::invalid_argument when the params are invalid, there is no ground under the
  /// robot (off the world), it would stand inside geometry, or its body overlaps geometry.
  SimulatedRobot(const RayCaster& world, robot::RobotModel model, double x, double y, double yaw,
                 const SimRobotParams& params = {}, double z_from = NAN);

  const robot::RobotModel& model() const override { return model_; }
  Eigen::Isometry3d odometry() const override;
  double time() const override { return time_; }
  robot::RobotScan take_scan(const data::TiltScanPattern& pattern) override;
  robot::FollowResult follow_segment(
      const Eigen::Vector2d& goal_odom,
      robot::Direction direction = robot::Direction::forward) override;

  /// Velocity control for one control period of `dt` [s], as a wheeled base executes a twist:
  /// turns in place by w * dt [rad/s * s], then drives v * dt straight along the new heading
  /// (backwards when v < 0) in steps of at most `step`, with the same terrain, fall, collision and
  /// slope checks as follow_segment. v and w are clamped to +-speed and +-turn_rate; time()
  /// advances by dt whatever happens. Odometry noise (OdometryNoise) is drawn once per motion,
  /// when the robot starts moving from a standstill: after construction, a call with v = w = 0,
  /// a stop, follow_segment or take_scan. A straight run from a standstill therefore drifts as
  /// one segment of its length does, and with the same seed exactly as that segment would.
  /// @return nullopt when the whole step was made; otherwise why the robot stopped, where it
  /// stands (it stays there) and `distance`, the part of |v| dt driven (`progress`: its fraction).
  /// @throws std::invalid_argument when dt is not finite and > 0 or v, w are not finite.
  std::optional<robot::FollowResult> step_velocity(double v, double w, double dt);

  const SimRobotParams& params() const { return params_; }

  /// Ground truth, for evaluation only: the true T_world_base.
  const Eigen::Isometry3d& true_pose_for_evaluation() const { return pose_.T_world_base; }
  /// Ground truth, for evaluation only: where the odometry frame lies in the world.
  const Eigen::Isometry3d& T_world_odom_for_evaluation() const { return T_world_odom_; }

 private:
  // Body meets a wall-like surface within `distance` ahead (behind when negative; 0: on any
  // side); the surface's name.
  std::optional<std::string> body_collision(const Eigen::Isometry3d& T_world_base,
                                            double distance) const;
  std::vector<double> contact_starts() const;
  struct Stop {
    robot::StopReason reason;
    std::string detail;
  };
  // The drift of one segment or motion (OdometryNoise), drawn from rng_.
  struct Drift {
    double e_dist = 0, e_yaw_rate = 0, e_turn = 0;
  };
  Drift draw_drift();
  // One in-place turn by `turn` [rad] (true turn scaled by 1 + e_turn); a stop, or nullopt.
  // Neither helper advances time_: their callers know how long the motion took.
  std::optional<Stop> turn_in_place(double turn, double e_turn);
  // One step of `ds` [m] by odometry along the heading; a stop, or nullopt after moving.
  std::optional<Stop> drive_step(double ds, double e_dist, double e_yaw_rate);

  const RayCaster* world_;
  robot::RobotModel model_;
  SimRobotParams params_;
  std::mt19937_64 rng_;
  TerrainPose pose_;  // true
  Eigen::Isometry3d T_world_odom_ = Eigen::Isometry3d::Identity();
  double odom_x_ = 0, odom_y_ = 0, odom_yaw_ = 0;  // integrated commands, odometry frame
  // Where the terrain is sampled: the base's ground point in the heading frame (world). The base
  // origin sits above the fitted plane along its normal, so it differs on slopes.
  double true_x_ = 0, true_y_ = 0, true_yaw_ = 0;
  double time_ = 0;
  std::uint64_t scans_ = 0;
  // Velocity control: the drift of the current motion; none while standing still.
  std::optional<Drift> motion_;
  // OdometryNoise::persistent: the run's one drift, once drawn.
  std::optional<Drift> persistent_drift_;
};

}  // namespace strata::sim
