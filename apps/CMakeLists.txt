# The YAML configuration of every parameter struct (apps/config/): a library so that the tests
# exercise the same code as the program.
add_library(strata_app_config STATIC
  config/visitor.hpp
  config/yaml_config.hpp
  config/yaml_loader.cpp
  config/yaml_printer.cpp
  config/visit_mapping.cpp
  config/visit_estimation.cpp
  config/visit_planning.cpp
  config/visit_sim.cpp
  config/stack_config.cpp
)
target_include_directories(strata_app_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_app_config PUBLIC strata::estimation strata::mapping strata::planning
  strata::sim strata::data PRIVATE yaml-cpp)
strata_configure_target(strata_app_config)

add_executable(strata
  main.cpp
  map_build.cpp
  map_info.cpp
  map_export.cpp
  report.cpp
  robot_info.cpp
  sim.cpp
  plan.cpp
  register.cpp
  parse_position.hpp
)
target_link_libraries(strata PRIVATE strata_app_config strata::mapping strata::planning strata::estimation strata::data strata::robot strata::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
strata_configure_target(strata)
