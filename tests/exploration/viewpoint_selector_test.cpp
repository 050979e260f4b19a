#include <gtest/gtest.h>

#include <algorithm>
#include <strata/exploration/viewpoint_selector.hpp>

#include "exploration/exploration_fixtures.hpp"

namespace strata::exploration {
namespace {

ExplorationParams quick(Strategy s = Strategy::paper, double alpha = 0.55) {
  ExplorationParams p;
  p.candidates.samples = 8;
  p.utility.strategy = s;
  p.utility.alpha = alpha;
  return p;
}

Decision decide(const test::ScannedWorld& w, const ExplorationParams& p,
                const Eigen::Isometry3d& robot) {
  ViewpointSelector selector(test::pioneer(), p);
  return selector.decide(w.map, w.layer, w.traversability, robot, 3);
}

TEST(ViewpointSelector, ChoosesAReachableCandidateAndItsPath) {
  const test::ScannedWorld& w = test::room_with_door();
  const Decision d = decide(w, quick(), test::on_floor(0.5, 0.2));
  ASSERT_TRUE(d.start);
  ASSERT_TRUE(d.chosen);
  ASSERT_EQ(d.evaluated.size(), 8u);
  const Candidate* best = d.best();
  ASSERT_NE(best, nullptr);
  for (const Evaluation& e : d.evaluated) EXPECT_LE(e.utility, d.evaluated[*d.chosen].utility);
  ASSERT_GE(d.path.size(), 2u);
  EXPECT_EQ(d.path.front(), *d.start);
  EXPECT_EQ(d.path.back(), best->patch);
  for (std::size_t i = 1; i < d.path.size(); ++i) {  // a walk from neighbour to neighbour
    const auto nb = mapping::neighbours8(w.map, d.path[i - 1]);
    EXPECT_NE(std::find(nb.begin(), nb.end(), std::optional<mapping::PatchRef>(d.path[i])),
              nb.end());
  }
  const Eigen::Vector3d contact =
      d.T_world_goal * Eigen::Vector3d(0, 0, test::pioneer().ground_z());
  EXPECT_NEAR(contact.z(), w.map.patches(best->patch.cell)[best->patch.index].mean, 1e-6);
  EXPECT_GT(d.evaluated[*d.chosen].gain, 0.0);
  EXPECT_GE(d.seconds.total, d.seconds.gain);
}

TEST(ViewpointSelector, AlphaZeroTakesTheCheapestAndAlphaOneTheMostInformative) {
  const test::ScannedWorld& w = test::room_with_door();
  const Decision cheap = decide(w, quick(Strategy::paper, 0.0), test::on_floor(0.5, 0.2));
  const Decision rich = decide(w, quick(Strategy::paper, 1.0), test::on_floor(0.5, 0.2));
  ASSERT_TRUE(cheap.chosen && rich.chosen);
  ASSERT_EQ(cheap.evaluated.size(), rich.evaluated.size());
  for (std::size_t i = 0; i < cheap.evaluated.size(); ++i) {  // the same sample, the same figures
    EXPECT_EQ(cheap.evaluated[i].candidate, rich.evaluated[i].candidate);
    EXPECT_EQ(cheap.evaluated[i].gain, rich.evaluated[i].gain);
  }
  const auto by_cost = [](const Evaluation& a, const Evaluation& b) { return a.cost < b.cost; };
  const auto by_gain = [](const Evaluation& a, const Evaluation& b) { return a.gain < b.gain; };
  EXPECT_EQ(cheap.evaluated[*cheap.chosen].cost,
            std::min_element(cheap.evaluated.begin(), cheap.evaluated.end(), by_cost)->cost);
  EXPECT_EQ(rich.evaluated[*rich.chosen].gain,
            std::max_element(rich.evaluated.begin(), rich.evaluated.end(), by_gain)->gain);
  EXPECT_NE(cheap.evaluated[*cheap.chosen].candidate, rich.evaluated[*rich.chosen].candidate);
  // max-gain is alpha = 1.
  const Decision max_gain = decide(w, quick(Strategy::max_gain, 0.3), test::on_floor(0.5, 0.2));
  EXPECT_EQ(max_gain.evaluated[*max_gain.chosen].candidate, rich.evaluated[*rich.chosen].candidate);
}

TEST(ViewpointSelector, NearestFrontierTakesTheCheapestOfAllCandidates) {
  const test::ScannedWorld& w = test::room_with_door();
  const Decision d = decide(w, quick(Strategy::nearest_frontier), test::on_floor(0.5, 0.2));
  ASSERT_TRUE(d.chosen);
  EXPECT_EQ(d.evaluated.size(), 1u);  // only the chosen one's gain is needed
  // The cheapest of the candidates that pass the line-of-sight and unseen-area test.
  const mapping::RaycastGrid grid(w.map);
  double cheapest = INFINITY;
  std::size_t kept = 0;
  for (Candidate c : d.candidates.candidates) {
    if (confirm_candidate(grid, w.layer, c, quick().candidates) != CandidateCheck::kept) continue;
    ++kept;
    cheapest = std::min(cheapest, c.travel_cost);
  }
  EXPECT_GT(kept, 10u);
  EXPECT_EQ(d.best()->travel_cost, cheapest);
  EXPECT_GT(d.evaluated[*d.chosen].gain, 0.0);  // evaluated for the chosen one
}

TEST(ViewpointSelector, NothingLeftToSeeOrNoGroundGivesNoViewpoint) {
  const Decision done = decide(test::closed_room(), quick(), test::on_floor(1.5, 1.0));
  EXPECT_TRUE(done.start);
  EXPECT_FALSE(done.chosen);
  EXPECT_EQ(done.best(), nullptr);
  EXPECT_TRUE(done.candidates.candidates.empty());
  const Decision lost = decide(test::room_with_door(), quick(), test::on_floor(40.0, 40.0));
  EXPECT_FALSE(lost.start);
  EXPECT_FALSE(lost.chosen);
  ExplorationParams bad = quick();
  bad.candidates.samples = 0;
  EXPECT_NE(validate(bad).find("candidates.samples"), std::string::npos);
  EXPECT_THROW(ViewpointSelector(test::pioneer(), bad), std::invalid_argument);
  EXPECT_TRUE(validate(ExplorationParams{}).empty());
}

TEST(ViewpointSelector, ARegionKeepsOnlyTheFrontiersAndCandidatesInside) {
  const test::ScannedWorld& w = test::room_with_door();
  const Decision all = decide(w, quick(), test::on_floor(0.5, 0.2));
  ASSERT_TRUE(all.chosen);
  // A box round the robot's half of the room, where every frontier lies: the same decision.
  ExplorationParams box = quick();
  box.region = {-100.0, -100.0, 100.0, 100.0};
  const Decision same = decide(w, box, test::on_floor(0.5, 0.2));
  ASSERT_TRUE(same.chosen);
  EXPECT_EQ(same.best()->patch, all.best()->patch);
  // A box beside the map: no frontier inside, so nothing is left to explore there.
  ExplorationParams away = quick();
  away.region = {50.0, 50.0, 60.0, 60.0};
  const Decision none = decide(w, away, test::on_floor(0.5, 0.2));
  EXPECT_FALSE(none.chosen);
  EXPECT_TRUE(none.frontiers.clusters.empty());
  EXPECT_GT(none.frontiers.dropped_patches, 0u);
  // Half of it: every candidate found stands inside.
  const double x_mid = all.best()->sensor.x();
  ExplorationParams half = quick();
  half.region.x_max = x_mid;
  const Decision west = decide(w, half, test::on_floor(0.5, 0.2));
  for (const Candidate& c : west.candidates.candidates) EXPECT_LE(c.sensor.x(), x_mid + 1e-9);
  // What the border leaves of a cluster is held to the minimum size like any cluster: a box
  // round the westmost patch of the largest cluster, 3 cells high, leaves at most 3 of it.
  ASSERT_FALSE(all.frontiers.clusters.empty());
  Eigen::Vector2d corner(INFINITY, 0.0);
  for (const mapping::PatchRef& p : all.frontiers.clusters[0].patches) {
    const Eigen::Vector2d c = w.map.cell_center(p.cell);
    if (c.x() < corner.x()) corner = c;
  }
  ExplorationParams cut = quick();
  cut.region = {-100.0, corner.y() - 0.15, corner.x() + 0.05, corner.y() + 0.15};
  const Decision cut_off = decide(w, cut, test::on_floor(0.5, 0.2));
  EXPECT_GT(cut_off.frontiers.dropped_patches, 0u);
  for (const FrontierCluster& c : cut_off.frontiers.clusters)
    EXPECT_GE(static_cast<int>(c.patches.size()), cut.frontier.min_frontier_cluster);
  ExplorationParams bad = quick();
  bad.region = {1.0, 0.0, 1.0, 5.0};
  EXPECT_NE(validate(bad).find("region"), std::string::npos);
}

}  // namespace
}  // namespace strata::exploration
