#include "visit_planning.hpp"

namespace strata::apps::config {

void visit(Visitor& v, planning::CostParams& p) {
  v.value("penalty_weight", p.penalty_weight);
  v.value("max_step", p.max_step);
}

void visit(Visitor& v, planning::Footprint& p) {
  v.value("length", p.length);
  v.value("width", p.width);
  v.value("robot_height", p.robot_height);
  v.value("max_slope", p.max_slope);
}

void visit(Visitor& v, planning::PlannerParams& p) {
  using planning::PlannerType;
  v.enumeration("type", p.type,
                {{PlannerType::prmstar, "prmstar"},
                 {PlannerType::lazyprmstar, "lazyprmstar"},
                 {PlannerType::rrtstar, "rrtstar"}});
  v.value("time_limit", p.time_limit);
  v.value("exact_reference", p.exact_reference);
  v.value("cost_tolerance", p.cost_tolerance);
  v.value("simplify", p.simplify);
  v.value("seed", p.seed);
  v.section("cost", p.cost);
  v.section("footprint", p.footprint);
}

}  // namespace strata::apps::config
