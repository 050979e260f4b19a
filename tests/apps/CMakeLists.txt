# The configuration and the build-map machinery, through the libraries the program is made of.
strata_add_test_suite(apps
  SOURCES
    config_test.cpp
  DEPS strata_app_config
)

# The strata program as a user runs it: one-line errors, non-zero exits, files that load.
add_test(NAME cli.end_to_end
  COMMAND ${CMAKE_COMMAND} -E env STRATA=$<TARGET_FILE:strata>
          STRATA_DATA_DIR_DEFAULT=${STRATA_DEFAULT_DATA_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh)
add_test(NAME cli.campus_plan
  COMMAND ${CMAKE_COMMAND} -E env STRATA=$<TARGET_FILE:strata>
          WORLD=${PROJECT_SOURCE_DIR}/data/worlds/campus.sdf
          bash ${CMAKE_CURRENT_SOURCE_DIR}/campus_plan_test.sh)
