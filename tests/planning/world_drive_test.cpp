// Paths a robot can follow (issue 10): the simulated Pioneer drives planned paths across the
// ground truth of the shipped worlds, over the campus bridge and under it, with no fall and no
// collision. A few paths only: the suite stays short.

#include <gtest/gtest.h>

#include <strata/mapping/traversability.hpp>

#include "planning/analytic_maps.hpp"
#include "planning/sim_scenes.hpp"

namespace strata::planning {
namespace {

using namespace test;

struct World {
  sim::RayCaster caster;
  mapping::MlsMap map;
  mapping::TraversabilityMap layer;
  explicit World(const std::string& name)
      : caster(sim::load_world(strata::test::world_file(name))),
        map(sim::ground_truth_map(caster)),
        layer(mapping::compute_traversability(map)) {}
};

// Plans, checks the plan against the exact optimum (computed here, after the query) and drives it.
Drive plan_and_drive(const World& w, MlsPlanner& planner, const Eigen::Vector3d& from,
                     const Eigen::Vector3d& to, PlanResult* out = nullptr) {
  const PlanResult r = planner.plan(from, to);
  EXPECT_EQ(r.status, PlanStatus::exact) << r.message;
  if (r.status != PlanStatus::exact) return {};
  EXPECT_TRUE(planner.check_path(r.waypoints).valid) << planner.check_path(r.waypoints).reason;
  const auto s = planner.patch_at(from), g = planner.patch_at(to);
  const double optimum = travel_costs(planner.graph(), *s).cost(*g);
  EXPECT_LE(r.cost, 1.10 * optimum);
  EXPECT_GE(r.cost, 0.90 * optimum);
  if (out) *out = r;
  Drive d = drive_path(w.caster, r.waypoints, from.z() + 0.3);
  EXPECT_TRUE(d.reached) << d.stop;
  // Odometry counts distance along the ground, so on a ramp the robot stops a few percent short
  // of a waypoint's x, y (it would localize and go on); on the flat it arrives.
  if (!d.at.empty()) {
    EXPECT_LT((d.at.back() - r.waypoints.back()).head<2>().norm(), 0.3);
  }
  return d;
}

TEST(WorldDrive, CampusOverTheBridgeUnderItAndAcross) {
  const World w("campus.sdf");
  MlsPlanner planner(w.map, w.layer, {});
  // Up the south ramp onto the deck (x = -15, deck at 1.5 m over y 8..16).
  PlanResult up;
  const Drive over = plan_and_drive(w, planner, {-15.0, -2.0, 0.0}, {-15.0, 12.0, 1.5}, &up);
  ASSERT_FALSE(over.at.empty());
  EXPECT_GT(over.at.back().z(), 1.5);
  // Along the passage under the deck, across the bridge's line, staying on the road.
  const Drive under = plan_and_drive(w, planner, {-20.0, 12.0, 0.0}, {-10.0, 12.0, 0.0});
  for (const Eigen::Vector3d& p : under.at) EXPECT_LT(p.z(), 0.6);
  // The acceptance pair across the campus.
  plan_and_drive(w, planner, {-20.0, -20.0, 0.0}, {20.0, 20.0, 0.0});
}

TEST(WorldDrive, IndoorFromTheFoyerIntoAUpperRoom) {
  const World w("indoor.sdf");
  MlsPlanner planner(w.map, w.layer, {});
  // Room B, south of its round table (whose 5 cm foot covers no cell centre, so the ground
  // truth does not hold it).
  plan_and_drive(w, planner, {0.0, 0.0, 0.0}, {13.0, 3.0, 0.0});
  // The lower rooms share no door: from room C (south-west) to room D (south-east) through the
  // corridor.
  plan_and_drive(w, planner, {5.0, -5.0, 0.0}, {13.0, -5.0, 0.0});
}

}  // namespace
}  // namespace strata::planning
