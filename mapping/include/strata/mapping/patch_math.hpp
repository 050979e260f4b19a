#pragma once
/// @file The two closed forms every module shares: the Kalman height update and patch entropy.

#include <cmath>

namespace strata::mapping {

struct Gaussian1 {
  double mean;
  double variance;
};

/// Fuses a height measurement z (variance var_m) into the estimate (mean, variance):
///   mu' = (var_m mu + var z) / (var + var_m),  var' = var var_m / (var + var_m).
inline Gaussian1 kalman_update(double mean, double variance, double z, double var_m) {
  const double s = variance + var_m;
  return {(var_m * mean + variance * z) / s, variance * var_m / s};
}

/// Entropy of a Gaussian patch, paper eq. (2): H(p) = 0.5 log(2 pi e sigma^2) [nat].
inline double patch_entropy(double variance) { return 0.5 * std::log(2.0 * M_PI * M_E * variance); }

}  // namespace strata::mapping
