// strata report: judge a pose graph (optionally optimised) and write report.json + report.html.

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <strata/data/trajectory.hpp>
#include <strata/estimation/g2o_io.hpp>
#include <strata/estimation/pose_graph_report.hpp>
#include <string>
#include <vector>

#include "commands.hpp"

namespace strata::apps {
namespace {

struct ReportOptions {
  std::string graph;
  bool optimize = false;
  std::string cost = "mahalanobis";
  std::string ground_truth;
  bool align = false;
  std::string loop_loss = "none";
  std::string out;
};

estimation::RobustLoss loss_from_string(const std::string& s) {
  if (s == "none") return estimation::RobustLoss::none;
  if (s == "huber") return estimation::RobustLoss::huber;
  if (s == "cauchy") return estimation::RobustLoss::cauchy;
  throw std::invalid_argument("--loop-loss must be 'none', 'huber' or 'cauchy', got '" + s + "'");
}

void run_report(const ReportOptions& o) {
  estimation::PoseGraphReportParams params;
  params.optimize = o.optimize;
  params.solve.cost = estimation::cost_model_from_string(o.cost);
  params.solve.loop_closure_loss = loss_from_string(o.loop_loss);
  params.align_se3 = o.align;
  std::vector<std::string> warnings;
  const estimation::PoseGraph graph = estimation::read_g2o(o.graph, &warnings);
  for (const std::string& w : warnings) std::cerr << "strata: warning: " << w << "\n";
  std::optional<std::vector<Eigen::Isometry3d>> truth;
  if (!o.ground_truth.empty()) {
    truth.emplace();
    for (const data::StampedPose& p : data::read_tum(o.ground_truth).poses)
      truth->push_back(p.T_world_body());
    if (truth->size() != graph.nodes.size()) {
      throw std::invalid_argument(
          o.ground_truth + " has " + std::to_string(truth->size()) + " poses but " + o.graph +
          " has " + std::to_string(graph.nodes.size()) + " nodes; pose i is compared with node i");
    }
  }
  const estimation::PoseGraphReport r = estimation::make_report(graph, params, truth);
  estimation::write_report(o.out, r);

  std::printf("nodes: %zu, edges: %zu (odometry %zu, loop closures %zu), components: %zu\n",
              r.nodes, r.edges, r.edges_by_kind[0], r.edges_by_kind[2], r.components);
  if (r.status) {
    std::printf("solve (%s): %s after %d iterations in %.3f s\n",
                estimation::to_string(r.cost_model), estimation::to_string(*r.status), r.iterations,
                r.solve_seconds);
  }
  std::printf("cost (%s): initial %.6g, final %.6g\n", estimation::to_string(r.cost_model),
              r.cost_initial, r.cost_final);
  std::printf("SE-Sync objective F: %.6g\n", r.se_sync_objective);
  std::printf("edges above the chi-square 95%% / 99%% quantile: %.2f%% / %.2f%%\n",
              100.0 * r.chi2_fraction_above_95, 100.0 * r.chi2_fraction_above_99);
  if (r.ground_truth_error) {
    std::printf("APE RMSE %.4g m, RPE RMSE %.4g m\n", r.ground_truth_error->ape.rmse,
                r.ground_truth_error->rpe.rmse);
  }
  std::printf("wrote %s/report.json and %s/report.html\n", o.out.c_str(), o.out.c_str());
  if (r.status && *r.status == estimation::SolveStatus::failed) {
    throw std::runtime_error("the solver failed: " + r.solver_message);
  }
}

}  // namespace

void add_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand("report", "Judge a pose graph: report.json and report.html");
  cmd->add_option("--graph", o->graph, "Pose graph (.g2o)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--optimize", o->optimize, "Optimise the graph before judging it");
  cmd->add_option("--cost", o->cost, "Cost model: mahalanobis or chordal (SE-Sync's F)")
      ->capture_default_str();
  cmd->add_option("--loop-loss", o->loop_loss,
                  "Robust loss on loop closures: none, huber or cauchy")
      ->capture_default_str();
  auto* truth = cmd->add_option("--ground-truth", o->ground_truth,
                                "TUM trajectory, pose i for node i (nodes by id)")
                    ->check(CLI::ExistingFile);
  cmd->add_flag("--align", o->align,
                "Umeyama SE(3)-align the estimate to the ground truth before the APE")
      ->needs(truth);
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->callback([o] { run_report(*o); });
}

}  // namespace strata::apps
