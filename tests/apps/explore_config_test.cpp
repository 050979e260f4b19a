// explore's configuration: what the loop holds once (one traversability for the pipeline and the
// planner, one cost for the Dijkstra and OMPL) stays one whichever section a file sets, and the
// robot's footprint carries over to the traversability it sizes.

#include <gtest/gtest.h>

#include <fstream>
#include <strata/mapping/traversability.hpp>
#include <strata/robot/robot_model.hpp>

#include "config/yaml_config.hpp"
#include "explore/explore_run.hpp"
#include "test_support.hpp"

namespace strata::apps {
namespace {

const robot::RobotModel& pioneer() {
  static const robot::RobotModel model =
      robot::load_robot_model(std::string(STRATA_SOURCE_DIR) + "/data/robots/pioneer2at.urdf");
  return model;
}

// explore_config() with `yaml` as the --config file.
config::StackConfig config_with(const std::string& yaml) {
  const std::filesystem::path file = test::temp_dir("explore_config") / "cfg.yaml";
  std::ofstream(file) << yaml;
  ExploreOptions o;
  o.config = file.string();
  return explore_config(o, pioneer());
}

std::string error_with(const std::string& yaml) {
  try {
    config_with(yaml);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError";
  return {};
}

void expect_one_traversability(const config::StackConfig& c) {
  const mapping::TraversabilityParams &a = c.planner.traversability, &b = c.pipeline.traversability;
  EXPECT_EQ(a.max_slope, b.max_slope);
  EXPECT_EQ(a.max_roughness, b.max_roughness);
  EXPECT_EQ(a.max_step, b.max_step);
  EXPECT_EQ(a.robot_height, b.robot_height);
  EXPECT_EQ(a.robot_radius, b.robot_radius);
  EXPECT_EQ(a.kernel_sigma, b.kernel_sigma);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(c.planner.cost.penalty_weight, c.exploration.travel.cost.penalty_weight);
  EXPECT_EQ(c.planner.cost.max_step, c.exploration.travel.cost.max_step);
}

TEST(ExploreConfig, WithoutAFileTheRobotSizesTheTraversability) {
  const config::StackConfig c = explore_config(ExploreOptions{}, pioneer());
  expect_one_traversability(c);
  EXPECT_DOUBLE_EQ(c.planner.traversability.robot_radius, 0.5 * c.planner.footprint.width);
  EXPECT_DOUBLE_EQ(c.planner.traversability.robot_height, c.planner.footprint.robot_height);
}

TEST(ExploreConfig, EitherSectionSetsTheOneTraversabilityAndCost) {
  const config::StackConfig c = config_with(
      "pipeline:\n  traversability: {max_step: 0.15}\n"
      "planner:\n  traversability: {max_slope: 0.3}\n"
      "exploration:\n  travel:\n    cost: {penalty_weight: 2.5}\n");
  expect_one_traversability(c);
  EXPECT_EQ(c.planner.traversability.max_step, 0.15);
  EXPECT_EQ(c.pipeline.traversability.max_slope, 0.3);
  EXPECT_EQ(c.planner.cost.penalty_weight, 2.5);
  // The same value in both is no conflict.
  const config::StackConfig same = config_with(
      "pipeline:\n  traversability: {max_step: 0.12}\nplanner:\n  traversability: {max_step: "
      "0.12}\n");
  EXPECT_EQ(same.pipeline.traversability.max_step, 0.12);
  EXPECT_EQ(same.planner.traversability.max_step, 0.12);
}

TEST(ExploreConfig, AWiderFootprintWidensTheTraversabilityItDidNotSet) {
  const config::StackConfig c =
      config_with("planner:\n  footprint: {width: 0.7, robot_height: 0.8}\n");
  expect_one_traversability(c);
  EXPECT_DOUBLE_EQ(c.pipeline.traversability.robot_radius, 0.35);
  EXPECT_DOUBLE_EQ(c.planner.traversability.robot_height, 0.8);
  // MCL's refresh reaches as far as the wider robot moves traversability.
  EXPECT_GE(c.pipeline.mcl.update_margin_cells,
            mapping::change_reach(c.pipeline.traversability, c.pipeline.map.resolution));
  // A radius the file sets itself stays (a margin beyond half the width, say).
  const config::StackConfig own =
      config_with("planner:\n  footprint: {width: 0.7}\n  traversability: {robot_radius: 0.4}\n");
  expect_one_traversability(own);
  EXPECT_EQ(own.pipeline.traversability.robot_radius, 0.4);
}

TEST(ExploreConfig, TwoValuesForOneAreAnErrorNamingBothKeys) {
  const std::string e = error_with(
      "pipeline:\n  traversability: {max_step: 0.15}\nplanner:\n  traversability: {max_step: "
      "0.2}\n");
  test::expect_one_line_with(e, "cfg.yaml");
  test::expect_one_line_with(e, "planner.traversability.max_step = 0.2");
  test::expect_one_line_with(e, "pipeline.traversability.max_step = 0.15");
  test::expect_one_line_with(error_with("planner:\n  cost: {max_step: 0.2}\nexploration:\n  "
                                        "travel:\n    cost: {max_step: 0.3}\n"),
                             "exploration.travel.cost.max_step = 0.3");
  // A key given at its default value is given all the same: which copy a file set is read
  // from the file, not guessed from which one differs from its default.
  const double default_step = mapping::TraversabilityParams{}.max_step;
  const std::string at_default =
      error_with("pipeline:\n  traversability: {max_step: " + std::to_string(default_step) +
                 "}\nplanner:\n  traversability: {max_step: 0.2}\n");
  test::expect_one_line_with(at_default, "planner.traversability.max_step = 0.2");
  test::expect_one_line_with(at_default, "pipeline.traversability.max_step = 0.1");
}

TEST(ExploreConfig, AFootprintResizesTheTraversabilityUnlessEitherCopyIsGiven) {
  // The radius given at the robot's own half width still holds against a wider footprint.
  const double own =
      explore_config(ExploreOptions{}, pioneer()).pipeline.traversability.robot_radius;
  const config::StackConfig c = config_with(
      "planner:\n  footprint: {width: 0.9}\npipeline:\n  traversability: {robot_radius: " +
      std::to_string(own) + "}\n");
  expect_one_traversability(c);
  EXPECT_NEAR(c.planner.traversability.robot_radius, own, 1e-6);
}

}  // namespace
}  // namespace strata::apps
