#pragma once
/// @file The utility of candidate viewpoints (paper eq. 4) and the exploration strategies.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace strata::exploration {

enum class Strategy {
  paper,             ///< Utility of paper eq. (4) with alpha, over the sampled candidates.
  nearest_frontier,  ///< Yamauchi 1998: the cheapest reachable candidate of all (alpha = 0).
  max_gain,          ///< Pure information gain: eq. (4) with alpha = 1.
};

/// "paper", "nearest-frontier", "max-gain".
const char* to_string(Strategy strategy);
/// The strategy named by to_string; nullopt for any other name.
std::optional<Strategy> parse_strategy(const std::string& name);

struct UtilityParams {
  /// alpha of eq. (4) in [0, 1]: 1 weighs only information gain, 0 only travel cost.
  double alpha = 0.55;
  Strategy strategy = Strategy::paper;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const UtilityParams& params);

/// The alpha a strategy uses: params.alpha for paper, 0 for nearest-frontier, 1 for max-gain.
double strategy_alpha(const UtilityParams& params);

/// One evaluated candidate.
struct Evaluation {
  std::size_t candidate = 0;  ///< Index into the candidate list.
  double gain = 0.0;          ///< I(v) [nat].
  double cost = 0.0;          ///< T(v), accumulated step cost.
  double utility = 0.0;       ///< u(v), set by score().
};

/// Paper eq. (4): u(v) = alpha I(v) / max_x I(x) + (1 - alpha) (max_x T(x) - T(v)) / max_x T(x),
/// the maxima over `evaluations`; a term whose maximum is 0 contributes 0 (all candidates equal
/// in it). Sets every utility and returns the index of the best (highest utility; ties: lower
/// cost, then the earlier one); nullopt when `evaluations` is empty.
/// @throws std::invalid_argument when alpha is outside [0, 1] or a gain or cost is negative or
/// not finite.
std::optional<std::size_t> score(std::vector<Evaluation>& evaluations, double alpha);

}  // namespace strata::exploration
