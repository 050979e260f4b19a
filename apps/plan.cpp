// strata plan: a path between two positions of a saved map, with the exact Dijkstra optimum
// (computed separately, after the query, which runs no exact search) printed beside it.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/mapping/map_range.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/locate.hpp>
#include <strata/planning/mls_planner.hpp>
#include <strata/planning/travel_costs.hpp>
#include <string>

#include "commands.hpp"
#include "parse_position.hpp"

namespace strata::apps {
namespace {

struct PlanOptions {
  std::string map, from, to, planner = "lazyprmstar", out;
  double time = 1.0;
};

// The 3D position a user means: the patch at x, y (closest to z if given, else the lowest
// traversable one). No patch there: an error naming the nearest traversable patch.
Eigen::Vector3d resolve(const mapping::MlsMap& map, const mapping::TraversabilityMap& layer,
                        const Position& p, const std::string& flag) {
  const std::string problem = mapping::range_problem(map, {p.x, p.y, p.z.value_or(0.0)}, flag);
  if (!problem.empty()) throw std::invalid_argument(problem);
  const auto ref = planning::locate_patch(map, layer, p.x, p.y, p.z);
  char where[64];
  std::snprintf(where, sizeof where, "(%.2f, %.2f)", p.x, p.y);
  if (!ref) {
    const auto near = planning::nearest_traversable(map, layer, p.x, p.y);
    std::string hint = " and no traversable patch within 50 m";
    if (near) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "; the nearest traversable patch is at %.2f,%.2f,%.2f",
                    near->x(), near->y(), near->z());
      hint = buf;
    }
    throw std::invalid_argument(flag + " " + where + " is on no patch of the map" + hint);
  }
  return {p.x, p.y, map.patches(ref->cell)[ref->index].mean};
}

void run_plan(const PlanOptions& o) {
  const auto type = planning::parse_planner_type(o.planner);
  if (!type) {
    throw std::invalid_argument("--planner must be prmstar, lazyprmstar or rrtstar, got '" +
                                o.planner + "'");
  }
  const mapping::MlsMap map = mapping::load_map(o.map);
  // .mls files carry no traversability: it is always computed for the map as loaded.
  const mapping::TraversabilityMap layer = mapping::compute_traversability(map);
  const Eigen::Vector3d start = resolve(map, layer, parse_position(o.from, "--from"), "--from");
  const Eigen::Vector3d goal = resolve(map, layer, parse_position(o.to, "--to"), "--to");

  planning::PlannerParams params;
  params.type = *type;
  params.time_limit = o.time;
  planning::MlsPlanner planner(map, layer, params);
  const planning::PlanResult r = planner.plan(start, goal);
  // The exact optimum for comparison: one Dijkstra over the patch graph, outside the query.
  double dijkstra = planning::TravelCosts::kUnreachable;
  const auto sref = planner.patch_at(start), gref = planner.patch_at(goal);
  if (sref && gref) dijkstra = planning::travel_costs(planner.graph(), *sref).cost(*gref);

  std::filesystem::create_directories(o.out);
  nlohmann::json j = {
      {"status", planning::to_string(r.status)},
      {"message", r.message},
      {"planner", planning::to_string(*type)},
      {"cost", std::isfinite(r.cost) ? nlohmann::json(r.cost) : nlohmann::json(nullptr)},
      {"length", r.length},
      {"dijkstra_cost",
       std::isfinite(dijkstra) ? nlohmann::json(dijkstra) : nlohmann::json(nullptr)},
      {"seconds", r.seconds},
      {"from", {start.x(), start.y(), start.z()}},
      {"to", {goal.x(), goal.y(), goal.z()}},
      {"waypoints", nlohmann::json::array()}};
  for (const auto& w : r.waypoints) j["waypoints"].push_back({w.x(), w.y(), w.z()});
  const std::string json_path = (std::filesystem::path(o.out) / "path.json").string();
  data::write_file_atomically(json_path, j.dump(2) + "\n");

  // The cells under the path, for the picture.
  std::vector<mapping::CellIndex> cells;
  for (std::size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
    const Eigen::Vector3d& a = r.waypoints[i];
    const Eigen::Vector3d& b = r.waypoints[i + 1];
    const int n = std::max(
        1, static_cast<int>(std::ceil((b - a).head<2>().norm() / (0.5 * map.resolution()))));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(k) / n);
      cells.push_back(map.cell_at(p.x(), p.y()));
    }
  }
  const std::string png_path = (std::filesystem::path(o.out) / "path.png").string();
  mapping::export_traversability_png(map, layer, png_path, cells);

  std::printf("status: %s%s%s\n", planning::to_string(r.status), r.message.empty() ? "" : ": ",
              r.message.c_str());
  if (std::isfinite(dijkstra)) {
    std::printf("dijkstra %.3f\n", dijkstra);
  } else {
    std::printf("dijkstra unreachable\n");
  }
  if (!r.waypoints.empty()) {
    // start == goal: both costs are 0 and there is no ratio to give.
    char versus[48] = "start = goal";
    if (dijkstra > 0.0)
      std::snprintf(versus, sizeof versus, "%+.1f%% vs dijkstra",
                    100.0 * (r.cost / dijkstra - 1.0));
    std::printf("ompl %.3f (%s, %.3f s, %zu waypoints, %.2f m, %s)\n", r.cost,
                planning::to_string(*type), r.seconds, r.waypoints.size(), r.length, versus);
  }
  std::printf("wrote %s and %s\n", json_path.c_str(), png_path.c_str());
  if (r.status != planning::PlanStatus::exact) exit_code() = 3;
}

}  // namespace

void add_plan(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan",
                                     "Plan a path on a map with OMPL; prints the exact Dijkstra "
                                     "optimum beside it (exit 3 unless exact)");
  cmd->add_option("--map", o->map, "Map file (.mls)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--from", o->from, "Start x,y[,z] [m]; z picks the level")->required();
  cmd->add_option("--to", o->to, "Goal x,y[,z] [m]")->required();
  cmd->add_option("--planner", o->planner, "prmstar, lazyprmstar or rrtstar")
      ->capture_default_str();
  cmd->add_option("--time", o->time, "Planning time limit [s]")->capture_default_str();
  cmd->add_option("--out", o->out, "Output folder for path.json and path.png")->required();
  cmd->callback([o] { run_plan(*o); });
}

}  // namespace strata::apps
