// The parameter server onto the stack's parameter structs, through the YAML loader.
#include "ros_nodes/ros_params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "config/yaml_config.hpp"
#include "ros/ros_environment.hpp"

namespace strata::apps {
namespace {

const auto* const kEnvironment = strata::ros::test::RosEnvironment::instance();

TEST(RosParams, StackSectionsOverrideTheirFieldsOnly) {
  ::ros::NodeHandle pnh("/params_override");
  pnh.setParam("loop/max_scans", 7);
  pnh.setParam("exploration/utility/alpha", 0.25);
  pnh.setParam("exploration/utility/strategy", std::string("max-gain"));
  pnh.setParam("pipeline/loops/enabled", false);
  pnh.setParam("seed", 3);  // a node parameter: left to the node
  config::StackConfig c;
  const config::StackConfig defaults;
  apply_ros_params(pnh, {"seed"}, c);
  EXPECT_EQ(c.loop.max_scans, 7);
  EXPECT_DOUBLE_EQ(c.exploration.utility.alpha, 0.25);
  EXPECT_EQ(c.exploration.utility.strategy, exploration::Strategy::max_gain);
  EXPECT_FALSE(c.pipeline.loops.enabled);
  EXPECT_EQ(c.loop.scan_interval, defaults.loop.scan_interval);
  EXPECT_EQ(config::print_config(c).find("max_scans: 7") != std::string::npos, true);
}

TEST(RosParams, UnknownKeysAndBadValuesNameTheParameter) {
  ::ros::NodeHandle a("/params_unknown");
  a.setParam("loop/max_scanz", 7);
  config::StackConfig c;
  try {
    apply_ros_params(a, {}, c);
    FAIL() << "an unknown key was accepted";
  } catch (const config::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/params_unknown/loop"), std::string::npos) << m;
    EXPECT_NE(m.find("max_scanz"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  ::ros::NodeHandle b("/params_stray");
  b.setParam("speeed", 1.0);
  EXPECT_THROW(apply_ros_params(b, {"speed"}, c), config::ConfigError);
  ::ros::NodeHandle d("/params_invalid");
  d.setParam("loop/scan_interval", -1.0);
  EXPECT_THROW(apply_ros_params(d, {}, c), config::ConfigError);
  ::ros::NodeHandle w("/params_type");
  w.setParam("loop/max_scans", std::string("many"));
  EXPECT_THROW(apply_ros_params(w, {}, c), config::ConfigError);
}

TEST(RosParams, XmlRpcValuesBecomeYaml) {
  XmlRpc::XmlRpcValue v;
  v["a"] = 1;
  v["b"] = 0.5;
  v["c"] = std::string("he said \"hi\"");
  v["d"][0] = true;
  v["d"][1] = 2;
  const std::string yaml = xmlrpc_to_yaml(v);
  EXPECT_EQ(yaml, R"({"a": 1, "b": 0.5, "c": "he said \"hi\"", "d": [true, 2]})");
}

}  // namespace
}  // namespace strata::apps
