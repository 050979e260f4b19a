#pragma once
/// @file Configuration fields of planning/'s parameter structs (see visitor.hpp).

#include <strata/planning/mls_planner.hpp>
#include <strata/planning/step_cost.hpp>
#include <strata/planning/surface_walk.hpp>

#include "visitor.hpp"

namespace strata::apps::config {

void visit(Visitor& v, planning::CostParams& p);
void visit(Visitor& v, planning::Footprint& p);
void visit(Visitor& v, planning::PlannerParams& p);

}  // namespace strata::apps::config
