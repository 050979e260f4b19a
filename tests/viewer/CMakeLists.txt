strata_add_test_suite(viewer
  SOURCES
    patch_blocks_test.cpp
    run_folder_test.cpp
    view_page_test.cpp
    run_report_test.cpp
  DEPS strata::viewer strata::estimation strata::mapping strata::data nlohmann_json::nlohmann_json
)

# The browser tests: headless Chromium opens the pages. They skip, saying so, without Chromium.
add_executable(viewer_browser_tests browser_test.cpp)
target_link_libraries(viewer_browser_tests PRIVATE strata::viewer strata::estimation strata::mapping
  strata::data PNG::PNG Threads::Threads GTest::gtest GTest::gtest_main)
target_include_directories(viewer_browser_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(viewer_browser_tests PRIVATE STRATA_DEFAULT_DATA_DIR="${STRATA_DEFAULT_DATA_DIR}")
strata_configure_target(viewer_browser_tests)
gtest_discover_tests(viewer_browser_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS browser TIMEOUT 120)

if(STRATA_BUILD_APPS)
  add_test(NAME viewer.view_cli
    COMMAND ${CMAKE_COMMAND} -E env STRATA=$<TARGET_FILE:strata> bash ${CMAKE_CURRENT_SOURCE_DIR}/view_cli_test.sh)
endif()
