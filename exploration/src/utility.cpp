#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/exploration/utility.hpp>

namespace strata::exploration {

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::nearest_frontier:
      return "nearest-frontier";
    case Strategy::max_gain:
      return "max-gain";
    case Strategy::paper:
      break;
  }
  return "paper";
}

std::optional<Strategy> parse_strategy(const std::string& name) {
  for (const Strategy s : {Strategy::paper, Strategy::nearest_frontier, Strategy::max_gain}) {
    if (name == to_string(s)) return s;
  }
  return std::nullopt;
}

std::string validate(const UtilityParams& p) {
  if (!(p.alpha >= 0.0 && p.alpha <= 1.0))
    return "alpha must be in [0, 1], got " + std::to_string(p.alpha);
  return {};
}

double strategy_alpha(const UtilityParams& p) {
  switch (p.strategy) {
    case Strategy::nearest_frontier:
      return 0.0;
    case Strategy::max_gain:
      return 1.0;
    case Strategy::paper:
      break;
  }
  return p.alpha;
}

std::optional<std::size_t> score(std::vector<Evaluation>& evaluations, double alpha) {
  if (!(alpha >= 0.0 && alpha <= 1.0)) {
    throw std::invalid_argument("score: alpha must be in [0, 1], got " + std::to_string(alpha));
  }
  double max_gain = 0.0, max_cost = 0.0;
  for (const Evaluation& e : evaluations) {
    if (!(e.gain >= 0.0) || !std::isfinite(e.gain) || !(e.cost >= 0.0) || !std::isfinite(e.cost)) {
      throw std::invalid_argument("score: gain and cost must be finite and >= 0, got gain " +
                                  std::to_string(e.gain) + " and cost " + std::to_string(e.cost));
    }
    max_gain = std::max(max_gain, e.gain);
    max_cost = std::max(max_cost, e.cost);
  }
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    Evaluation& e = evaluations[i];
    const double g = max_gain > 0.0 ? e.gain / max_gain : 0.0;
    const double c = max_cost > 0.0 ? (max_cost - e.cost) / max_cost : 0.0;
    e.utility = alpha * g + (1.0 - alpha) * c;  // eq. (4)
    if (!best || e.utility > evaluations[*best].utility ||
        (e.utility == evaluations[*best].utility && e.cost < evaluations[*best].cost)) {
      best = i;
    }
  }
  return best;
}

}  // namespace strata::exploration
