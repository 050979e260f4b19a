#pragma once
/// @file Parameters of the explored / frontier classification and of frontier clustering
/// (DESIGN.md section 5, paper section 3.1).

#include <strata/mapping/patch_math.hpp>
#include <string>

namespace strata::exploration {

struct FrontierParams {
  /// A patch with all 8 neighbours is explored once its entropy (paper eq. 2) is below this
  /// [nat]. Default: the entropy of sigma = 0.05 m, about -1.577 nat.
  double explored_entropy = mapping::patch_entropy(0.05 * 0.05);
  /// A patch whose last this many observations improved neither its entropy nor its neighbour
  /// count counts as explored all the same (the stagnation rule); 0 switches the rule off.
  int stagnation_observations = 3;
  /// An observation improves the entropy when it falls by at least this [nat], and only while
  /// the entropy was still at or above explored_entropy (below it, more measurements do not bring
  /// the patch closer to explored).
  double min_entropy_decrease = 0.01;
  /// Frontier clusters of fewer patches are dropped: they generate no candidates.
  int min_frontier_cluster = 5;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const FrontierParams& params);

}  // namespace strata::exploration
