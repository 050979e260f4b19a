#include "stack_config.hpp"

#include "yaml_config.hpp"

namespace strata::apps::config {

void visit(Visitor& v, SimConfig& c) {
  v.section("robot", c.robot);
  v.section("drive", c.drive);
  v.section("ground_truth", c.ground_truth);
}

void visit(Visitor& v, StackConfig& c) {
  v.section("pipeline", c.pipeline);
  v.section("planner", c.planner);
  v.section("exploration", c.exploration);
  v.section("loop", c.loop);
  v.section("sim", c.sim);
}

void load_config(const std::string& path, StackConfig& config, KeySet* given) {
  load_yaml_file(
      path, [&](Visitor& v) { visit(v, config); }, given);
}

std::string print_config(const StackConfig& config) {
  StackConfig copy = config;
  return "# strata configuration: every key with its value. A file given to --config needs only\n"
         "# the keys it changes; angles are in radians, lengths in metres.\n" +
         print_yaml([&](Visitor& v) { visit(v, copy); });
}

}  // namespace strata::apps::config
