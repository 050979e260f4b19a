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
  view.cpp
  parse_position.hpp
)
target_link_libraries(strata PRIVATE strata::mapping strata::planning strata::estimation strata::data strata::robot strata::sim strata::viewer CLI11::CLI11 nlohmann_json::nlohmann_json)
strata_configure_target(strata)
install(TARGETS strata RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
