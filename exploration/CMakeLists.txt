# Exploration (DESIGN.md section 5): the explored / frontier layer, frontier clusters, candidate
# viewpoints, travel costs, information gain and utility, and the loop (Explorer) built on them.
strata_add_module(exploration
  SOURCES
    src/exploration_layer.cpp
    src/frontier_clusters.cpp
    src/scan_rays.cpp
    src/information_gain.cpp
    src/travel_costs.cpp
    src/candidates.cpp
    src/utility.cpp
    src/viewpoint_selector.cpp
    src/follow_path.cpp
    src/explorer.cpp
    src/explorer_paths.cpp
    src/explorer_params.cpp
    src/stand_ground.cpp
    src/coverage.cpp
  PUBLIC_DEPS strata::estimation strata::planning strata::mapping strata::robot strata::data Eigen3::Eigen
  PRIVATE_DEPS Threads::Threads
)
