#include "visit_exploration.hpp"

#include "visit_mapping.hpp"
#include "visit_planning.hpp"
#include "visit_sim.hpp"

namespace strata::apps::config {

void visit(Visitor& v, exploration::FrontierParams& p) {
  v.value("explored_entropy", p.explored_entropy);
  v.value("stagnation_observations", p.stagnation_observations);
  v.value("min_entropy_decrease", p.min_entropy_decrease);
  v.value("min_frontier_cluster", p.min_frontier_cluster);
}

void visit(Visitor& v, exploration::TravelParams& p) {
  v.section("cost", p.cost);
  v.value("start_search_radius", p.start_search_radius);
}

void visit(Visitor& v, exploration::CandidateParams& p) {
  v.value("beam_azimuths", p.beam_azimuths);
  v.value("beam_elevations", p.beam_elevations);
  v.value("min_beam_distance", p.min_beam_distance);
  v.value("max_beam_distance", p.max_beam_distance);
  v.value("sensor_height_tolerance", p.sensor_height_tolerance);
  v.value("frontier_stride", p.frontier_stride);
  v.value("min_unseen_area", p.min_unseen_area);
  v.value("unseen_azimuths", p.unseen_azimuths);
  v.value("unseen_elevations", p.unseen_elevations);
  v.value("unseen_range", p.unseen_range);
  v.value("unseen_depth", p.unseen_depth);
  v.value("samples", p.samples);
  v.value("seed", p.seed);
}

void visit(Visitor& v, exploration::GainParams& p) {
  v.value("unknown_cell_gain", p.unknown_cell_gain);
  v.value("unknown_band", p.unknown_band);
  v.section("noise", p.noise);
}

void visit(Visitor& v, exploration::UtilityParams& p) {
  using exploration::Strategy;
  v.value("alpha", p.alpha);
  v.enumeration("strategy", p.strategy,
                {{Strategy::paper, "paper"},
                 {Strategy::nearest_frontier, "nearest-frontier"},
                 {Strategy::max_gain, "max-gain"}});
}

void visit(Visitor& v, exploration::Region& p) {
  v.value("x_min", p.x_min);
  v.value("y_min", p.y_min);
  v.value("x_max", p.x_max);
  v.value("y_max", p.y_max);
}

void visit(Visitor& v, exploration::ExplorationParams& p) {
  v.section("frontier", p.frontier);
  v.section("travel", p.travel);
  v.section("candidates", p.candidates);
  v.section("gain", p.gain);
  v.section("utility", p.utility);
  v.section("region", p.region);
  v.section("scan_pattern", p.scan_pattern);
}

void visit(Visitor& v, exploration::LoopParams& p) {
  v.value("scan_interval", p.scan_interval);
  v.value("explored_scan_interval", p.explored_scan_interval);
  v.value("localize_interval", p.localize_interval);
  v.value("max_scans", p.max_scans);
  v.value("max_decisions", p.max_decisions);
  v.value("useless_gain_ratio", p.useless_gain_ratio);
  v.value("max_stalls", p.max_stalls);
  v.value("min_progress", p.min_progress);
  v.value("blocked_radius", p.blocked_radius);
  v.value("failed_radius", p.failed_radius);
  v.value("max_failures_per_decision", p.max_failures_per_decision);
  v.value("back_out_distance", p.back_out_distance);
  v.value("max_back_outs", p.max_back_outs);
  v.value("stand_radius", p.stand_radius);
}

}  // namespace strata::apps::config
