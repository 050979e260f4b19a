// Pose-graph benchmark: solve time to the optimum on the SE-Sync benchmark graphs, with the
// SE-Sync objective F reached against the published optimum. Prints a table and writes JSON.
// Usage: pose_graph_bench [--data DIR] [--repeat N] [--threads N] [--all] [--json FILE]

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <strata/data/atomic_file.hpp>
#include <strata/estimation/g2o_io.hpp>
#include <strata/estimation/pose_graph_solver.hpp>
#include <strata/estimation/se_sync_objective.hpp>
#include <string>
#include <vector>

#include "bench_flags.hpp"
#include "bench_timer.hpp"

namespace {

using namespace strata;
using estimation::CostModel;

struct Graph {
  const char* file;
  double published_F;  // Rosen et al., IJRR 2019, Tables 1 and 2
};

struct Run {
  estimation::PoseGraphSolveResult result;
  double F = 0.0;
  double seconds_to_half_percent = -1.0;  // first iterate with F <= 1.005 f*, chordal only
};

Run solve(const estimation::PoseGraph& g, CostModel model, int threads, double published) {
  estimation::PoseGraphSolveParams p;
  p.cost = model;
  p.num_threads = threads;
  Run run{estimation::optimize_pose_graph(g, p), 0.0, -1.0};
  run.F = estimation::se_sync_objective(run.result.graph);
  if (model == CostModel::chordal) {  // the chordal cost is F / 2 at every iterate
    for (const auto& it : run.result.trace) {
      if (2.0 * it.cost <= 1.005 * published) {
        run.seconds_to_half_percent = it.seconds;
        break;
      }
    }
  }
  return run;
}

}  // namespace

// estimation_bench includes this file with STRATA_BENCH_ENTRY renamed, to run it in one go.
#ifndef STRATA_BENCH_ENTRY
#define STRATA_BENCH_ENTRY main
#endif
int STRATA_BENCH_ENTRY(int argc, char** argv) {
  const strata::bench::Flags flags(argc, argv,
                                   {{"--data", strata::bench::default_data_dir()},
                                    {"--repeat", "3"},
                                    {"--threads", "1"},
                                    {"--json", "pose_graph_bench.json"}},
                                   {"--all"});
  if (!flags.ok()) {
    std::cerr << flags.usage("pose_graph_bench") << "\n";
    return 2;
  }
  const std::string data_dir = flags.text("--data"), json_path = flags.text("--json");
  const int repeat = std::max(1, flags.integer("--repeat")),
            threads = std::max(1, flags.integer("--threads"));
  const bool all = flags.has("--all");
  const std::string dir = data_dir + "/se_sync_pose_graphs";
  if (!std::filesystem::is_directory(dir)) {
    std::cerr << "pose_graph_bench: no pose graphs at " << dir << " (set STRATA_DATA_DIR)\n";
    return 1;
  }
  std::vector<Graph> graphs = {{"sphere2500.g2o", 1.687e3}, {"torus3D.g2o", 2.423e4}};
  if (all) graphs.insert(graphs.end(), {{"parking-garage.g2o", 1.263e0}, {"intel.g2o", 5.235e1}});

  nlohmann::json report;
  report["repeat"] = repeat;
  report["threads"] = threads;
  report["runs"] = nlohmann::json::array();
  std::printf(
      "strata pose-graph benchmark (Ceres LM, SPARSE_NORMAL_CHOLESKY/CHOLMOD, %d thread(s), best "
      "of %d)\n\n",
      threads, repeat);
  std::printf("%-20s %-12s %8s %8s %9s %6s %12s %12s %8s %10s\n", "graph", "model", "init s",
              "best s", "median s", "iters", "F reached", "F published", "gap %", "to 0.5% s");
  for (const Graph& gr : graphs) {
    const estimation::PoseGraph g = estimation::read_g2o(dir + "/" + gr.file);
    for (CostModel model : {CostModel::chordal, CostModel::mahalanobis}) {
      Run best;  // the outcome is deterministic; only the time varies between repeats
      const bench::Timing t = bench::time_it(
          repeat, [] {}, [&] { best = solve(g, model, threads, gr.published_F); });
      const double gap = 100.0 * (best.F - gr.published_F) / gr.published_F;
      char to_half[16] = "-";
      if (best.seconds_to_half_percent >= 0) {
        std::snprintf(to_half, sizeof to_half, "%.3f", best.seconds_to_half_percent);
      }
      std::printf("%-20s %-12s %8.3f %8.3f %9.3f %6d %12.6g %12.4g %8.3f %10s\n", gr.file,
                  estimation::to_string(model), best.result.initialization_seconds, t.best_s,
                  t.median_s, best.result.iterations, best.F, gr.published_F, gap, to_half);
      report["runs"].push_back({{"graph", gr.file},
                                {"nodes", g.nodes.size()},
                                {"edges", g.edges.size()},
                                {"model", estimation::to_string(model)},
                                {"status", estimation::to_string(best.result.status)},
                                {"iterations", best.result.iterations},
                                {"initialization_seconds", best.result.initialization_seconds},
                                {"solve_seconds_best", t.best_s},
                                {"solve_seconds_median", t.median_s},
                                {"seconds_to_within_0.5_percent", best.seconds_to_half_percent},
                                {"cost_final", best.result.cost_final},
                                {"se_sync_objective", best.F},
                                {"published_optimum", gr.published_F},
                                {"gap_percent", gap}});
    }
  }
  std::printf(
      "\nbest/median s: chordal initialization + Levenberg-Marquardt to the default tolerance "
      "(relative cost change 1e-5);\nto 0.5%% s: wall time until an iterate's F is within 0.5%% of "
      "the published optimum (chordal model).\nThe mahalanobis model optimises a different cost, "
      "so its F "
      "stays above the published optimum.\n");
  strata::data::write_file_atomically(json_path, report.dump(2) + "\n");
  std::printf("\nwrote %s\n", json_path.c_str());
  return 0;
}
