strata_add_test_suite(planning
  SOURCES
    dijkstra_test.cpp
    patch_graph_test.cpp
    travel_costs_test.cpp
    planner_test.cpp
    planner_update_test.cpp
    vertical_top_test.cpp
    world_drive_test.cpp
    planner_limits_test.cpp
  DEPS strata::planning strata::sim strata::robot strata::mapping strata::data
)
target_compile_definitions(planning_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
