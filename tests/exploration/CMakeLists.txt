strata_add_test_suite(exploration
  SOURCES
    exploration_layer_test.cpp
    frontier_clusters_test.cpp
    utility_test.cpp
    information_gain_test.cpp
    travel_costs_test.cpp
    candidates_test.cpp
    viewpoint_selector_test.cpp
    explorer_test.cpp
    explorer_campus_test.cpp
    explorer_robot_test.cpp
  DEPS strata::exploration strata::sim strata::robot strata::planning strata::mapping strata::data
)
target_compile_definitions(exploration_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
