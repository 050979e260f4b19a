include(GoogleTest)
# Real third-party data lives beside the repository; STRATA_DATA_DIR overrides at run time.
set(STRATA_DEFAULT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")

# strata_add_test_suite(<module> SOURCES ... DEPS ...): one executable per module.
function(strata_add_test_suite module)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${module}_tests ${ARG_SOURCES})
  target_link_libraries(${module}_tests PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${module}_tests PRIVATE
    STRATA_DEFAULT_DATA_DIR="${STRATA_DEFAULT_DATA_DIR}")
  strata_configure_target(${module}_tests)
  # Labelled by module: the sanitizer pass in CI picks its suites by label (scripts/sanitize.sh).
  gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

add_subdirectory(data)
add_subdirectory(mapping)
add_subdirectory(estimation)
add_subdirectory(planning)
add_subdirectory(robot)
add_subdirectory(exploration)
add_subdirectory(viewer)
if(STRATA_HAVE_ROS)
  add_subdirectory(ros)
endif()
if(STRATA_BUILD_APPS)
  add_subdirectory(apps)
endif()
add_subdirectory(fuzz)

# The installed libraries, used by a project of their own (find_package(strata)).
add_test(NAME install.consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.sh ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/consumer_work)
set_tests_properties(install.consumer PROPERTIES TIMEOUT 600)
