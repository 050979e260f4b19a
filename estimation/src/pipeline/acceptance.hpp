#pragma once
// Internal: the pipeline's acceptance of a registration and of MCL's estimate (DESIGN.md 7).

#include <optional>
#include <strata/estimation/mcl.hpp>
#include <strata/estimation/pipeline_params.hpp>
#include <strata/estimation/registration_result.hpp>
#include <string>

namespace strata::estimation::detail {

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

}  // namespace strata::estimation::detail
