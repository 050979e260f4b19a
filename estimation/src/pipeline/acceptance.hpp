#pragma once
// Internal: the pipeline's acceptance of a registration and of MCL's estimate (DESIGN.md 7).

#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <strata/estimation/mcl.hpp>
#include <strata/estimation/pipeline_params.hpp>
#include <strata/estimation/registration_result.hpp>
#include <string>
#include <utility>

namespace strata::estimation::detail {

/// Translation [m] and rotation angle [rad] of the difference of two poses.
std::pair<double, double> difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

/// Why a registration is not taken; empty when it is. `dt` [m] and `dr` [rad]: its correction
/// of the prediction; `driven`: metres by odometry since the last accepted one; `since_fix`:
/// metres since a localization between scans moved the prediction, nullopt when none did.
std::string rejection_reason(const RegistrationResult& reg, double dt, double dr, double driven,
                             std::optional<double> since_fix, const AcceptanceParams& a);

/// MCL's estimate, `dt` [m] and `dr` [rad] from odometry's, is taken only from a converged
/// filter and within what odometry can be off after `driven` metres since the last registration
/// (plus 2 m for the filter's own spread).
bool mcl_plausible(const PoseEstimate& e, double dt, double dr, const AcceptanceParams& a,
                   double driven);

/// Registers the scan from a guess of T_map_base.
using RegisterFrom = std::function<RegistrationResult(const Eigen::Isometry3d&)>;

/// A scan's registration `reg`, from `guess`, judged by rejection_reason against the prediction
/// T_pred (T_map_base; T_bs: the sensor on the base). When rejected, it is registered again from
/// `guess` turned about the vertical through its position by k * a.retry_heading_step, k = 1, -1,
/// 2, -2, ... up to a.retry_heading_steps, and the one of lowest fitness that passes replaces
/// `reg` (`turned` set). Returns the reason `reg` is not taken, empty when it is.
std::string judge_or_retry(RegistrationResult& reg, const Eigen::Isometry3d& guess,
                           const RegisterFrom& register_from, const Eigen::Isometry3d& T_pred,
                           const Eigen::Isometry3d& T_bs, double driven,
                           std::optional<double> since_fix, const AcceptanceParams& a,
                           bool& turned);

}  // namespace strata::estimation::detail
