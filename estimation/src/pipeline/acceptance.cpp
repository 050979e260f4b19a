#include "acceptance.hpp"

#include <cmath>

namespace strata::estimation::detail {

std::pair<double, double> difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::Isometry3d d = a.inverse() * b;
  return {d.translation().norm(), Eigen::AngleAxisd(d.linear()).angle()};
}

std::string rejection_reason(const RegistrationResult& reg, double dt, double dr, double driven,
                             std::optional<double> since_fix, const AcceptanceParams& a) {
  const double max_t = a.max_translation + a.max_translation_per_metre * driven;
  const double max_r = a.max_rotation + a.max_rotation_per_metre * driven;
  if (!reg.ok()) return reg.reason;
  if (reg.inlier_ratio < a.min_inlier_ratio) {
    return "inlier ratio " + std::to_string(reg.inlier_ratio) + " below " +
           std::to_string(a.min_inlier_ratio);
  }
  if (reg.fitness > a.max_fitness) {
    return "fitness " + std::to_string(reg.fitness) + " m^2 above " + std::to_string(a.max_fitness);
  }
  if (dt > max_t || dr > max_r) {
    return "correction of " + std::to_string(dt) + " m, " + std::to_string(dr * 180.0 / M_PI) +
           " deg is larger than odometry can be off";
  }
  if (since_fix && a.max_translation_after_localization > 0.0) {
    const double max_fix =
        a.max_translation_after_localization + a.max_translation_per_metre * *since_fix;
    if (dt > max_fix) {
      return "correction of " + std::to_string(dt) + " m is larger than the localization " +
             std::to_string(*since_fix).substr(0, 4) + " m before can be off";
    }
  }
  return {};
}

std::string judge_or_retry(RegistrationResult& reg, const Eigen::Isometry3d& guess,
                           const RegisterFrom& register_from, const Eigen::Isometry3d& T_pred,
                           const Eigen::Isometry3d& T_bs, double driven,
                           std::optional<double> since_fix, const AcceptanceParams& a,
                           bool& turned) {
  const auto reason_for = [&](const RegistrationResult& g) {
    const auto [dt, dr] = difference(T_pred, g.T_target_source * T_bs.inverse());
    return rejection_reason(g, dt, dr, driven, since_fix, a);
  };
  turned = false;
  std::string reason = reason_for(reg);
  if (reason.empty()) return reason;
  // Odometry's heading can be off by more than registration's basin (AcceptanceParams).
  std::optional<RegistrationResult> best;
  for (int k = 1; k <= a.retry_heading_steps; ++k) {
    for (const int sign : {1, -1}) {
      Eigen::Isometry3d T = guess;
      T.linear() = Eigen::AngleAxisd(sign * k * a.retry_heading_step, Eigen::Vector3d::UnitZ())
                       .toRotationMatrix() *
                   guess.linear();
      RegistrationResult g = register_from(T);
      if (reason_for(g).empty() && (!best || g.fitness < best->fitness)) best = std::move(g);
    }
  }
  if (!best) return reason;
  reg = std::move(*best);
  turned = true;
  return {};
}

bool mcl_plausible(const PoseEstimate& e, double dt, double dr, const AcceptanceParams& a,
                   double driven) {
  const double gate_t = a.max_translation + a.max_translation_per_metre * (driven + 2.0);
  return e.converged && dt <= gate_t && dr <= a.max_rotation + 0.1;
}

}  // namespace strata::estimation::detail
