strata_add_test_suite(planning
  SOURCES
    dijkstra_test.cpp
    planner_test.cpp
  DEPS strata::planning strata::mapping strata::data
)
