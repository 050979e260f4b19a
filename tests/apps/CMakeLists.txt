# The configuration and the build-map machinery, through the libraries the program is made of.
strata_add_test_suite(apps
  SOURCES
    config_test.cpp
    explore_config_test.cpp
    build_map_3dtk_test.cpp
    build_map_log_test.cpp
    progress_test.cpp
  DEPS strata_app_config strata_app_run strata::sim strata::robot nlohmann_json::nlohmann_json
)
target_compile_definitions(apps_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The strata program as a user runs it: one-line errors, non-zero exits, files that load.
add_test(NAME cli.end_to_end
  COMMAND ${CMAKE_COMMAND} -E env STRATA=$<TARGET_FILE:strata>
          STRATA_DATA_DIR_DEFAULT=${STRATA_DEFAULT_DATA_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh)
add_test(NAME cli.campus_plan
  COMMAND ${CMAKE_COMMAND} -E env STRATA=$<TARGET_FILE:strata>
          WORLD=${PROJECT_SOURCE_DIR}/data/worlds/campus.sdf
          bash ${CMAKE_CURRENT_SOURCE_DIR}/campus_plan_test.sh)

# build-map end to end, with the output checker that the killed runs are judged by.
add_executable(check_outputs check_outputs.cpp)
target_link_libraries(check_outputs PRIVATE strata_app_run strata::viewer strata::estimation strata::mapping strata::data
  nlohmann_json::nlohmann_json)
strata_configure_target(check_outputs)
add_test(NAME cli.build_map
  COMMAND ${CMAKE_COMMAND} -E env STRATA=$<TARGET_FILE:strata> CHECK=$<TARGET_FILE:check_outputs>
          SRC=${PROJECT_SOURCE_DIR} STRATA_DATA_DIR_DEFAULT=${STRATA_DEFAULT_DATA_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/build_map_cli_test.sh)

# explore end to end: bad input, the configuration, a small world to the end, SIGKILL, SIGINT.
add_test(NAME cli.explore
  COMMAND ${CMAKE_COMMAND} -E env STRATA=$<TARGET_FILE:strata> STRATA_SOURCE=${PROJECT_SOURCE_DIR}
          CHECK=$<TARGET_FILE:check_outputs>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/explore_cli_test.sh)

# A few SIGKILL trials of the long commands (bench/kill_trials.sh runs 50 of each).
add_test(NAME cli.kill_trials
  COMMAND ${CMAKE_COMMAND} -E env STRATA=$<TARGET_FILE:strata> CHECK=$<TARGET_FILE:check_outputs>
          "COMMANDS=map-build report build-map"
          bash ${PROJECT_SOURCE_DIR}/bench/kill_trials.sh 3)
