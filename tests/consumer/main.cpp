// Builds a flat 4 x 4 m floor patch by patch, judges it, plans across it, and checks the answer:
// what a user of the installed strata::mapping and strata::planning does first.

#include <cmath>
#include <cstdio>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/mls_planner.hpp>

int main() {
  strata::mapping::MlsMap map;
  strata::mapping::Patch floor;
  floor.variance = 1e-4f;
  floor.count = 10;
  for (int x = -20; x < 20; ++x) {
    for (int y = -20; y < 20; ++y) map.set_patches({x, y}, &floor, 1);
  }
  const strata::mapping::TraversabilityMap layer = strata::mapping::compute_traversability(map);
  strata::planning::MlsPlanner planner(map, layer);
  const strata::planning::PlanResult r = planner.plan({-1.0, -1.0, 0.0}, {1.0, 1.0, 0.0});
  const double straight = std::hypot(2.0, 2.0);
  std::printf("consumer: %zu patches, plan %s, cost %.3f (straight line %.3f)\n", map.patch_count(),
              strata::planning::to_string(r.status), r.cost, straight);
  const bool ok = r.status == strata::planning::PlanStatus::exact && r.cost >= straight - 1e-6 &&
                  r.cost <= 1.1 * straight;
  return ok ? 0 : 1;
}
