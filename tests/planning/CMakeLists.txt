strata_add_test_suite(planning
  SOURCES
    dijkstra_test.cpp
    patch_graph_test.cpp
    travel_costs_test.cpp
    planner_test.cpp
    planner_update_test.cpp
  DEPS strata::planning strata::mapping strata::data
)
