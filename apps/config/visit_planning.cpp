#include "visit_planning.hpp"

#include "visit_mapping.hpp"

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
  v.value("clearance", p.clearance);
}

void visit(Visitor& v, planning::PlannerParams& p) {
  using planning::PlannerType;
  v.enumeration("type", p.type,
                {{PlannerType::prmstar, "prmstar"},
                 {PlannerType::lazyprmstar, "lazyprmstar"},
                 {PlannerType::rrtstar, "rrtstar"}});
  v.value("time_limit", p.time_limit);
  v.value("max_checks", p.max_checks);
  v.value("roadmap_density", p.roadmap_density);
  v.value("roadmap_min_vertices", p.roadmap_min_vertices);
  v.value("roadmap_neighbours", p.roadmap_neighbours);
  v.value("simplify", p.simplify);
  v.value("simplify_margin", p.simplify_margin);
  v.value("seed", p.seed);
  v.section("cost", p.cost);
  v.section("footprint", p.footprint);
  v.section("traversability", p.traversability);
}

}  // namespace strata::apps::config
