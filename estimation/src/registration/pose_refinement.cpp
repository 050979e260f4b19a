// Internal: alternating association and robust Ceres solves, then the verdict.

#include "pose_refinement.hpp"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plane_residual.hpp"

namespace strata::estimation::detail {
namespace {

std::unique_ptr<ceres::LossFunction> make_loss(const RefineParams& params) {
  if (params.loss == ResidualLoss::cauchy) {
    return std::make_unique<ceres::CauchyLoss>(params.loss_scale);
  }
  return std::make_unique<ceres::HuberLoss>(params.loss_scale);
}

// Residual blocks of one association; the loss is shared, so the problem must not own it.
std::size_t add_residuals(ceres::Problem& problem, const std::vector<Eigen::Vector3d>& points,
                          const std::vector<Correspondence>& corr, ceres::LossFunction* loss,
                          double* delta) {
  std::size_t added = 0;
  for (const Correspondence& c : corr) {
    if (c.n.isZero()) continue;
    auto* cost = new PlaneResidual(points[static_cast<std::size_t>(c.source)], c.q, c.n);
    problem.AddResidualBlock(cost, loss, delta);
    ++added;
  }
  return added;
}

// The rounds' residuals in batches of kBatch (PlaneResidualBatch), robustly weighted at delta = 0.
constexpr std::size_t kBatch = 128;

std::size_t add_batched_residuals(ceres::Problem& problem,
                                  const std::vector<Eigen::Vector3d>& points,
                                  const std::vector<Correspondence>& corr,
                                  const ceres::LossFunction& loss, double* delta) {
  std::size_t added = 0;
  std::vector<PlaneResidualBatch::Item> items;
  items.reserve(kBatch);
  auto flush = [&] {
    if (items.empty()) return;
    problem.AddResidualBlock(new PlaneResidualBatch(std::move(items)), nullptr, delta);
    items.clear();
    items.reserve(kBatch);
  };
  for (const Correspondence& c : corr) {
    if (c.n.isZero()) continue;
    const Eigen::Vector3d& p0 = points[static_cast<std::size_t>(c.source)];
    const double r0 = c.n.dot(p0 - c.q);
    double rho[3];
    loss.Evaluate(r0 * r0, rho);
    items.push_back({p0, c.q, c.n, std::sqrt(std::max(rho[1], 0.0))});
    ++added;
    if (items.size() == kBatch) flush();
  }
  flush();
  return added;
}

ceres::Problem::Options problem_options() {
  ceres::Problem::Options o;
  o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  o.disable_all_safety_checks = true;  // tens of thousands of blocks on one known-good block
  return o;
}

// T <- Exp(omega) T, then translated by tau (the perturbation of plane_residual.hpp).
Eigen::Isometry3d apply_delta(const double* delta, const Eigen::Isometry3d& T) {
  Eigen::Matrix3d R;
  exp_and_left_jacobian(Eigen::Vector3d(delta[0], delta[1], delta[2]), R, nullptr);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = R * T.linear();
  out.translation() = R * T.translation() + Eigen::Vector3d(delta[3], delta[4], delta[5]);
  return out;
}

// The robustly weighted Gauss-Newton Hessian of an association, with rotations taken about the
// centroid c of the points and scaled by their RMS distance L to it, so that both blocks are in
// metres: a row is (((p - c) x n) / L, n). Its eigenvalues count the points that support each
// direction (a point whose plane's normal lies along it gives up to 1): a plane leaves three
// directions with none, a corridor one.
struct Spectrum {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double L = 1.0;
  Eigen::Matrix<double, 6, 1> values = Eigen::Matrix<double, 6, 1>::Zero();  // ascending
  Eigen::Matrix<double, 6, 6> vectors = Eigen::Matrix<double, 6, 6>::Identity();

  // Smallest / largest eigenvalue.
  double conditioning() const {
    return values[5] > 0.0 ? std::max(values[0], 0.0) / values[5] : 0.0;
  }
  // The directions supported by less than `support` that move the robot over the ground:
  // mostly along x, y or about the vertical (in these coordinates; rows 2, 3, 4 of a
  // direction). A weak tilt is left alone: gravity gives roll and pitch (the odometry's, with
  // tilt_from_odometry); indoors the only weak directions (2 registrations in 130) are tilts.
  std::vector<int> weak(double support) const {
    std::vector<int> out;
    for (int k = 0; k < 6 && values[k] < support; ++k) {
      if (vectors.col(k).segment<3>(2).squaredNorm() > 0.5) out.push_back(k);
    }
    return out;
  }
  // A perturbation (omega, tau) of apply_delta in these coordinates, and back.
  Eigen::Matrix<double, 6, 1> scaled(const double* d) const {
    const Eigen::Vector3d omega(d[0], d[1], d[2]), tau(d[3], d[4], d[5]);
    Eigen::Matrix<double, 6, 1> x;
    x << L * omega, tau + omega.cross(c);
    return x;
  }
  void unscale(const Eigen::Matrix<double, 6, 1>& x, double* d) const {
    const Eigen::Vector3d omega = x.head<3>() / L, tau = x.tail<3>() - omega.cross(c);
    for (int i = 0; i < 3; ++i) {
      d[i] = omega[i];
      d[3 + i] = tau[i];
    }
  }
  // Removes from `d` its components along the directions `ks`.
  void project_off(const std::vector<int>& ks, double* d) const {
    Eigen::Matrix<double, 6, 1> x = scaled(d);
    for (const int k : ks) x -= vectors.col(k) * vectors.col(k).dot(x);
    unscale(x, d);
  }
};

Spectrum spectrum(const std::vector<Eigen::Vector3d>& points,
                  const std::vector<Correspondence>& corr, const ceres::LossFunction& loss) {
  Spectrum s;
  std::size_t m = 0;
  for (const Correspondence& k : corr) {
    if (k.n.isZero()) continue;
    s.c += points[static_cast<std::size_t>(k.source)];
    ++m;
  }
  if (m == 0) return s;
  s.c /= static_cast<double>(m);
  double l2 = 0.0;
  for (const Correspondence& k : corr) {
    if (!k.n.isZero()) l2 += (points[static_cast<std::size_t>(k.source)] - s.c).squaredNorm();
  }
  s.L = std::max(std::sqrt(l2 / static_cast<double>(m)), 1e-6);
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  for (const Correspondence& k : corr) {
    if (k.n.isZero()) continue;
    const Eigen::Vector3d& p = points[static_cast<std::size_t>(k.source)];
    const double r = k.n.dot(p - k.q);
    double rho[3];
    loss.Evaluate(r * r, rho);  // rho[1]: the weight iteratively reweighted least squares uses
    Eigen::Matrix<double, 6, 1> j;
    j << (p - s.c).cross(k.n) / s.L, k.n;
    H += rho[1] * j * j.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(H);
  s.values = eig.eigenvalues();
  s.vectors = eig.eigenvectors();
  return s;
}

// The perturbation of apply_delta that takes `from` to `to`.
void delta_between(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, double* d) {
  const Eigen::AngleAxisd turn(to.linear() * from.linear().transpose());
  const Eigen::Vector3d omega = turn.angle() * turn.axis();
  const Eigen::Vector3d tau = to.translation() - turn.toRotationMatrix() * from.translation();
  for (int i = 0; i < 3; ++i) {
    d[i] = omega[i];
    d[3 + i] = tau[i];
  }
}

void transform_points(const std::vector<Eigen::Vector3f>& source, const Eigen::Isometry3d& T,
                      std::vector<Eigen::Vector3d>& out) {
  out.resize(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) out[i] = T * source[i].cast<double>();
}

}  // namespace

RegistrationResult failed_result(const Eigen::Isometry3d& T_init, RegistrationFailure failure,
                                 const std::string& reason) {
  RegistrationResult r;
  r.T_target_source = T_init;
  r.status = RegistrationStatus::failed;
  r.failure = failure;
  r.reason = reason;
  return r;
}

namespace {

// The rounds and the verdict from T_init. With `hold`, each round's step is projected off the
// directions its association supports by less than params.min_direction_support, and the
// covariance gets 1 m along those left at the end. `verdict` receives the verdict's spectrum.
RegistrationResult refine_rounds(const std::vector<Eigen::Vector3f>& source,
                                 const Eigen::Isometry3d& T_init, const Associate& associate,
                                 const RefineParams& params, const Associate* finish, bool hold,
                                 Spectrum& verdict) {
  if (source.empty()) {
    return failed_result(T_init, RegistrationFailure::invalid_input, "empty source cloud");
  }
  const auto loss = make_loss(params);
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;  // 6 unknowns
  solver.max_num_iterations = params.solver_iterations;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;

  RegistrationResult result;
  Eigen::Isometry3d T = T_init;
  std::vector<Eigen::Vector3d> points;
  std::vector<Correspondence> corr;
  // Two phases: rounds on an evenly strided subset of about params.subsample_points points find
  // the basin at a fraction of the cost, then rounds on every point finish from there.
  std::vector<Eigen::Vector3f> subset;
  // Then, with `finish`, rounds on every point with that association.
  struct Phase {
    const std::vector<Eigen::Vector3f>* points;
    const Associate* associate;
  };
  std::vector<Phase> phases = {{&source, &associate}};
  const auto cap = static_cast<std::size_t>(params.subsample_points);
  if (cap > 0 && source.size() > 2 * cap) {
    const std::size_t stride = (source.size() + cap - 1) / cap;
    for (std::size_t i = 0; i < source.size(); i += stride) subset.push_back(source[i]);
    phases = {{&subset, &associate}, {&source, &associate}};
  }
  if (finish) phases.push_back({&source, finish});
  bool converged = false;
  int round = 0;
  // Association by nearest cell or point can cycle between a few states near the optimum; a
  // pose coming back to within tolerance of one of the last few counts as converged. (A scan in
  // the door of a room, with few walls mapped around it, cycled through 11 poses a few
  // millimetres apart until the round limit: MappingPipeline.RegistrationAgainstTheTrueMap...)
  constexpr std::size_t kCycle = 16;
  auto near = [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    const Eigen::Isometry3d d = a.inverse() * b;
    return Eigen::AngleAxisd(d.linear()).angle() < params.rotation_tolerance &&
           d.translation().norm() < params.translation_tolerance;
  };
  // Where the finishing rounds do not settle in the rounds left, leave too few correspondences
  // or the solver fails in them, the pose they started from stands.
  std::optional<Eigen::Isometry3d> T_converged;
  for (const Phase& phase : phases) {
    const bool finishing = phase.associate == finish;
    if (finishing) {
      if (!converged) break;
      T_converged = T;
    }
    converged = false;
    std::vector<Eigen::Isometry3d> recent;
    for (; round < params.max_iterations && !converged; ++round) {
      transform_points(*phase.points, T, points);
      corr.clear();
      (*phase.associate)(points, corr);
      double delta[6] = {0, 0, 0, 0, 0, 0};
      ceres::Problem problem(problem_options());
      const std::size_t m = add_batched_residuals(problem, points, corr, *loss, delta);
      if (finishing && m < static_cast<std::size_t>(params.min_correspondences)) break;
      if (m < static_cast<std::size_t>(params.min_correspondences)) {
        RegistrationResult r = failed_result(T, RegistrationFailure::too_few_correspondences,
                                             std::to_string(m) + " correspondences (at least " +
                                                 std::to_string(params.min_correspondences) +
                                                 " needed) in round " + std::to_string(round + 1));
        r.iterations = round + 1;
        r.solver_iterations = result.solver_iterations;
        return r;
      }
      ceres::Solver::Summary summary;
      ceres::Solve(solver, &problem, &summary);
      if (summary.termination_type == ceres::FAILURE) {
        // The finishing rounds only refine a pose that converged already: that pose stands.
        if (finishing) break;
        return failed_result(T, RegistrationFailure::solver_failure, summary.message);
      }
      result.iterations = round + 1;
      result.solver_iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
      if (hold) {
        const Spectrum round_spectrum = spectrum(points, corr, *loss);
        round_spectrum.project_off(round_spectrum.weak(params.min_direction_support), delta);
      }
      T = apply_delta(delta, T);
      converged =
          Eigen::Vector3d(delta[0], delta[1], delta[2]).norm() < params.rotation_tolerance &&
          Eigen::Vector3d(delta[3], delta[4], delta[5]).norm() < params.translation_tolerance;
      for (std::size_t k = 0; k + 1 < recent.size() && !converged; ++k)
        converged = near(recent[k], T);
      recent.push_back(T);
      if (recent.size() > kCycle) recent.erase(recent.begin());
    }
  }
  if (T_converged && !converged) {
    T = *T_converged;
    converged = true;
  }

  // The verdict is taken on a fresh association at the final pose.
  transform_points(source, T, points);
  corr.clear();
  associate(points, corr);
  double delta[6] = {0, 0, 0, 0, 0, 0};
  ceres::Problem problem(problem_options());
  result.correspondences = add_residuals(problem, points, corr, loss.get(), delta);
  result.T_target_source = T;
  std::size_t inliers = 0, fit_n = 0;
  double fit_sum = 0.0;
  for (const Correspondence& c : corr) {
    if (!c.counted) continue;
    if (c.distance <= params.max_correspondence_distance) {
      fit_sum += c.distance * c.distance;
      ++fit_n;
    }
    if (c.distance < params.inlier_distance) ++inliers;
  }
  result.fitness = fit_n > 0 ? fit_sum / static_cast<double>(fit_n) : 0.0;
  result.inlier_ratio = static_cast<double>(inliers) / static_cast<double>(source.size());
  verdict = spectrum(points, corr, *loss);
  result.conditioning = verdict.conditioning();

  auto fail = [&](RegistrationFailure f, const std::string& why) {
    result.status = RegistrationStatus::failed;
    result.failure = f;
    result.reason = why;
    return result;
  };
  if (result.correspondences < static_cast<std::size_t>(params.min_correspondences)) {
    return fail(RegistrationFailure::too_few_correspondences,
                std::to_string(result.correspondences) + " correspondences at the final pose");
  }
  if (problem.NumResidualBlocks() > 0) {
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &result.final_cost, nullptr, nullptr,
                     nullptr);
  }
  if (result.conditioning < params.degeneracy_threshold) {
    return fail(RegistrationFailure::degenerate,
                "degenerate geometry: Hessian eigenvalue ratio " +
                    std::to_string(result.conditioning) + " below " +
                    std::to_string(params.degeneracy_threshold) +
                    " (a plane or corridor leaves the pose unconstrained)");
  }
  if (result.inlier_ratio < params.min_inlier_ratio) {
    return fail(RegistrationFailure::low_inlier_ratio,
                "inlier ratio " + std::to_string(result.inlier_ratio) + " below " +
                    std::to_string(params.min_inlier_ratio));
  }
  if (!converged) {
    return fail(RegistrationFailure::not_converged,
                "still moving after " + std::to_string(params.max_iterations) + " rounds");
  }

  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(cov_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{delta, delta}};
  if (!covariance.Compute(blocks, &problem)) {
    return fail(RegistrationFailure::degenerate, "covariance is rank deficient");
  }
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> cov;
  covariance.GetCovarianceBlock(delta, delta, cov.data());
  // Ceres assumes unit-variance residuals; scale by the estimated residual variance.
  const double dof = std::max(1.0, static_cast<double>(result.correspondences) - 6.0);
  result.covariance = cov * (2.0 * result.final_cost / dof);
  if (hold) {
    // What the registration does not know, it does not claim to: 1 m along each held direction
    // (in the scaled coordinates; 1 m / L rad where it is a turn).
    const std::vector<int> held = verdict.weak(params.min_direction_support);
    result.held_directions = static_cast<int>(held.size());
    for (const int k : held) {
      double u[6];
      verdict.unscale(verdict.vectors.col(k), u);
      const Eigen::Map<const Eigen::Matrix<double, 6, 1>> v(u);
      result.covariance += v * v.transpose();
    }
  }
  result.status = RegistrationStatus::converged;
  result.failure = RegistrationFailure::none;
  result.reason.clear();
  return result;
}

}  // namespace

RegistrationResult refine_pose(const std::vector<Eigen::Vector3f>& source,
                               const Eigen::Isometry3d& T_init, const Associate& associate,
                               const RefineParams& params, const Associate* finish,
                               const Eigen::Isometry3d* T_guess) {
  Spectrum verdict;
  RegistrationResult free =
      refine_rounds(source, T_init, associate, params, finish, false, verdict);
  const std::vector<int> weak = verdict.weak(params.min_direction_support);
  if (!T_guess || params.min_direction_support <= 0.0 || !free.ok() || weak.empty()) return free;
  // Back to the guess along the weak directions (to first order), the rest where the rounds
  // found it; then rounds that keep them there.
  double d[6];
  delta_between(*T_guess, free.T_target_source, d);
  Eigen::Matrix<double, 6, 1> x = verdict.scaled(d), back = Eigen::Matrix<double, 6, 1>::Zero();
  for (const int k : weak) back -= verdict.vectors.col(k) * verdict.vectors.col(k).dot(x);
  verdict.unscale(back, d);
  RegistrationResult held = refine_rounds(source, apply_delta(d, free.T_target_source), associate,
                                          params, finish, true, verdict);
  held.iterations += free.iterations;
  held.solver_iterations += free.solver_iterations;
  return held;
}

}  // namespace strata::estimation::detail
