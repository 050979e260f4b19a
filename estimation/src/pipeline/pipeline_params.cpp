#include <strata/estimation/mapping_pipeline.hpp>
#include <strata/estimation/pipeline_params.hpp>

namespace strata::estimation {
namespace {

bool positive(double v) { return v > 0.0 && std::isfinite(v); }
bool non_negative(double v) { return v >= 0.0 && std::isfinite(v); }

std::string prefixed(const std::string& where, const std::string& problem) {
  return problem.empty() ? problem : where + ": " + problem;
}

}  // namespace

MclParams pipeline_mcl_defaults() {
  MclParams p;
  p.kidnap_ratio = 0.0;
  p.local_ratio = 0.0;
  // Registration refines the estimate: 250 beams (half the default) keep the APE of the
  // simulated logs (tests/estimation/mapping_pipeline_test.cpp: indoor 0.10 m, campus 0.007 m;
  // pipeline_bench's 100-scan campus log 0.03 m) at half the likelihood evaluations, which were
  // the largest stage. Fewer particles (500) made the indoor log worse (0.11-0.12 m, maps 3 cm).
  p.num_particles = 1000;
  p.max_beams = 250;
  // Candidacy follows traversability, which moves K + 1 = 2 cells from a change at the Pioneer's
  // radius and 0.1 m cells (validate() checks the pair); the default 8 refreshes 16 times the
  // area around every touched cell.
  p.update_margin_cells = 2;
  return p;
}

RegistrationParams pipeline_registration_defaults() {
  RegistrationParams p;
  p.coarse.method = CoarseMethod::none;
  p.refine.translation_tolerance = 2e-3;
  p.refine.rotation_tolerance = 2e-4;
  return p;
}

PoseGraphSolveParams pipeline_graph_defaults() {
  PoseGraphSolveParams p;
  p.cost = CostModel::mahalanobis;
  p.chordal_initialization = false;
  p.loop_closure_loss = RobustLoss::huber;
  p.max_iterations = 50;
  return p;
}

std::string validate(const MappingPipelineParams& p) {
  std::string s;
  if (!(s = prefixed("map", validate(p.map))).empty()) return s;
  if (!(s = prefixed("insert", validate(p.insert))).empty()) return s;
  if (!(s = prefixed("traversability", validate(p.traversability))).empty()) return s;
  if (!(s = prefixed("preprocess", validate(p.preprocess))).empty()) return s;
  if (!(s = prefixed("registration", validate(p.registration))).empty()) return s;
  if (!(s = prefixed("mcl", validate(p.mcl))).empty()) return s;
  const int reach = mapping::propagation_iterations(p.traversability, p.map.resolution) + 1;
  if (p.mcl.update_margin_cells < reach) {
    return "mcl.update_margin_cells must be >= traversability's reach, " + std::to_string(reach) +
           " cells";
  }
  if (!(s = prefixed("graph", validate(p.graph))).empty()) return s;
  const AcceptanceParams& a = p.acceptance;
  if (!(a.min_inlier_ratio >= 0.0 && a.min_inlier_ratio <= 1.0))
    return "acceptance.min_inlier_ratio must be in [0, 1]";
  if (!positive(a.max_fitness)) return "acceptance.max_fitness must be > 0 m^2";
  if (!positive(a.max_translation) || !positive(a.max_rotation) ||
      !non_negative(a.max_translation_per_metre) || !non_negative(a.max_rotation_per_metre)) {
    return "acceptance.max_translation and max_rotation must be > 0, their growth per metre >= 0";
  }
  if (!non_negative(a.max_translation_after_localization)) {
    return "acceptance.max_translation_after_localization must be >= 0 m (0: off)";
  }
  if (a.min_localization_beams < 0) return "acceptance.min_localization_beams must be >= 0";
  if (!positive(a.retry_heading_step) || a.retry_heading_step > M_PI / 4 ||
      a.retry_heading_steps < 0 || a.retry_heading_steps > 8) {
    return "acceptance.retry_heading_step must be in (0, pi/4] rad and retry_heading_steps in "
           "0..8";
  }
  const LoopClosureParams& l = p.loops;
  if (!positive(l.search_radius)) return "loops.search_radius must be > 0 m";
  if (l.min_separation < 1) return "loops.min_separation must be >= 1";
  if (l.max_candidates < 0) return "loops.max_candidates must be >= 0";
  if (l.retry_after < 1) return "loops.retry_after must be >= 1";
  if (!positive(l.voxel_size)) return "loops.voxel_size must be > 0 m";
  if (!(l.min_inlier_ratio >= 0.0 && l.min_inlier_ratio <= 1.0))
    return "loops.min_inlier_ratio must be in [0, 1]";
  if (!positive(l.max_fitness) || !positive(l.max_translation) || !positive(l.max_rotation)) {
    return "loops.max_fitness, max_translation and max_rotation must be > 0";
  }
  const MetascanParams& m = p.metascan;
  if (m.scans < 1) return "metascan.scans must be >= 1";
  if (!positive(m.voxel_size)) return "metascan.voxel_size must be > 0 m";
  if (m.refinement_rounds < 0) return "metascan.refinement_rounds must be >= 0";
  if (!positive(m.refinement_radius)) return "metascan.refinement_radius must be > 0 m";
  const OdometryEdgeNoise& n = p.odometry_noise;
  if (!non_negative(n.translation_per_metre) || !positive(n.translation_floor) ||
      !non_negative(n.yaw_per_metre) || !non_negative(n.yaw_per_radian) ||
      !positive(n.rotation_floor) || !positive(n.vertical) || !positive(n.tilt)) {
    return "odometry_noise: the floors, vertical and tilt must be > 0, the rates >= 0";
  }
  if (!positive(p.registration_sigma_translation) || !positive(p.registration_sigma_rotation)) {
    return "registration_sigma_translation and registration_sigma_rotation must be > 0";
  }
  if (!positive(p.rebuild_translation) || !positive(p.rebuild_rotation)) {
    return "rebuild_translation and rebuild_rotation must be > 0";
  }
  return {};
}

const char* to_string(RegistrationTarget target) {
  return target == RegistrationTarget::map ? "map" : "scans";
}

const char* to_string(ScanVerdict v) {
  switch (v) {
    case ScanVerdict::first:
      return "first";
    case ScanVerdict::registered:
      return "registered";
    case ScanVerdict::rejected:
      return "rejected";
    case ScanVerdict::unregistered:
      return "unregistered";
  }
  return "?";
}

namespace {

// Every stage but total, in pipeline order: one list for the sum and for the reports.
constexpr std::pair<const char*, double StageSeconds::*> kStages[] = {
    {"preprocess", &StageSeconds::preprocess},
    {"mcl", &StageSeconds::mcl},
    {"registration", &StageSeconds::registration},
    {"insertion", &StageSeconds::insertion},
    {"layers", &StageSeconds::layers},
    {"graph", &StageSeconds::graph},
    {"loop_closure", &StageSeconds::loop_closure},
    {"optimization", &StageSeconds::optimization},
    {"refinement", &StageSeconds::refinement},
    {"rebuild", &StageSeconds::rebuild}};

}  // namespace

StageSeconds& StageSeconds::operator+=(const StageSeconds& o) {
  for (const auto& [name, stage] : kStages) this->*stage += o.*stage;
  total += o.total;
  return *this;
}

std::vector<std::pair<const char*, double>> StageSeconds::named() const {
  std::vector<std::pair<const char*, double>> out;
  for (const auto& [name, stage] : kStages) out.emplace_back(name, this->*stage);
  return out;
}

}  // namespace strata::estimation
