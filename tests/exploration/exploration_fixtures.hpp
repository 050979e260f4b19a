#pragma once
// Fixtures of the exploration tests: the shipped robot, small simulated worlds scanned into maps
// with every derived layer, and analytic maps.

#include <Eigen/Geometry>
#include <strata/exploration/exploration_layer.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/world.hpp>
#include <string>
#include <vector>

#include "robot/robot_fixtures.hpp"
#include "robot/sim_worlds.hpp"
#include "test_support.hpp"

namespace strata::exploration::test {

inline const robot::RobotModel& pioneer() {
  static const robot::RobotModel model = robot::load_robot_model(strata::test::pioneer_urdf());
  return model;
}

/// The robot standing on flat floor at height 0, at (x, y) heading yaw.
inline Eigen::Isometry3d on_floor(double x, double y, double yaw = 0.0) {
  Eigen::Isometry3d T(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  T.translation() << x, y, -pioneer().ground_z();
  return T;
}

/// A room with a door: inside [-3, 3] x [-2, 2] m, walls 2.5 m high and 0.2 m thick, no
/// ceiling, a 1 m door in the east wall (y in [-0.5, 0.5]) onto open floor that reaches x = 12.
inline std::string room_with_door_models() {
  using strata::test::aabb_model;
  return aabb_model("floor", -3.2, -6.0, -0.2, 12.0, 6.0, 0.0) +
         aabb_model("wall_west", -3.2, -2.2, 0.0, -3.0, 2.2, 2.5) +
         aabb_model("wall_north", -3.0, 2.0, 0.0, 3.2, 2.2, 2.5) +
         aabb_model("wall_south", -3.0, -2.2, 0.0, 3.2, -2.0, 2.5) +
         aabb_model("wall_east_n", 3.0, 0.5, 0.0, 3.2, 2.0, 2.5) +
         aabb_model("wall_east_s", 3.0, -2.0, 0.0, 3.2, -0.5, 2.5);
}

/// A map scanned in a world, with its layers brought up to date scan by scan.
struct ScannedWorld {
  mapping::MlsMap map;
  ExplorationLayer layer;
  mapping::TraversabilityMap traversability;

  ScannedWorld(const std::string& models, const std::vector<Eigen::Isometry3d>& poses,
               const std::string& name) {
    const auto dir = strata::test::temp_dir(name);
    const sim::RayCaster caster(
        sim::load_world(strata::test::write_world(dir, name + ".sdf", models)));
    const auto lines = robot::scan_lines(robot::scan_pattern_for(pioneer().laser()), pioneer());
    traversability = mapping::compute_traversability(map);
    std::uint64_t seed = 1;
    for (const Eigen::Isometry3d& T : poses) {
      sim::LidarParams lp;
      lp.seed = seed++;
      const mapping::InsertStats st =
          mapping::insert_scan(map, sim::simulate_scan(caster, pioneer(), lines, T, lp));
      layer.update(map, st.delta);
      mapping::update_traversability(traversability, map, st.delta);
    }
  }
};

/// The room with a door scanned from four places inside.
inline const ScannedWorld& room_with_door() {
  static const ScannedWorld w(
      room_with_door_models(),
      {on_floor(-1.5, 0.0), on_floor(0.0, 1.0), on_floor(1.5, -0.8), on_floor(0.5, 0.2)},
      "door_room");
  return w;
}

/// The closed room of the simulator tests (with a ceiling) scanned from six places.
inline const ScannedWorld& closed_room() {
  static const ScannedWorld w(strata::test::box_room_models(),
                              {on_floor(-1.8, 0.0), on_floor(0.0, 1.0), on_floor(1.8, -0.8),
                               on_floor(0.5, -1.0), on_floor(-1.0, -1.0), on_floor(1.5, 1.0)},
                              "closed_room");
  return w;
}

}  // namespace strata::exploration::test
