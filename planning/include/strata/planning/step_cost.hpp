#pragma once
/// @file The travel cost of one step between neighbouring patches (paper eq. 1).

#include <cmath>
#include <string>

namespace strata::planning {

struct CostParams {
  double penalty_weight = 1.0;  ///< w: how much poorly traversable patches cost extra [m].
  double max_step = 0.10;       ///< Largest height change of one step [m] (as traversability's).
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const CostParams& params);

/// c(p, p') = dist(p, p') + w (1 / t(p') - 1), paper eq. (1); `dist` is the 3D distance between the
/// patch centres [m] and t(p') > 0 the traversability of the patch entered.
inline double step_cost(double dist, double t_entered, double penalty_weight) {
  return dist + penalty_weight * (1.0 / t_entered - 1.0);
}

}  // namespace strata::planning
