strata_add_module(planning
  SOURCES
    src/step_cost.cpp
    src/patch_graph.cpp
    src/patch_graph_update.cpp
    src/dijkstra.cpp
    src/travel_costs.cpp
    src/locate.cpp
    src/surface_walk.cpp
    src/ompl_surface.cpp
    src/reusable_lazy_prm.cpp
    src/mls_planner.cpp
    src/planner_update.cpp
    src/planner_paths.cpp
  PUBLIC_DEPS strata::mapping Eigen3::Eigen
  PRIVATE_DEPS strata_ompl
)
