#include <strata/planning/step_cost.hpp>

namespace strata::planning {

std::string validate(const CostParams& p) {
  if (!(p.penalty_weight >= 0.0) || !std::isfinite(p.penalty_weight)) {
    return "penalty_weight must be >= 0, got " + std::to_string(p.penalty_weight);
  }
  if (!(p.max_step > 0.0) || !std::isfinite(p.max_step)) {
    return "max_step must be > 0 m, got " + std::to_string(p.max_step);
  }
  return {};
}

}  // namespace strata::planning
