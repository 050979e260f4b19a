# Viewer (issue 13): the self-contained 3D view of a map or a run (strata view) and the run report,
# which embeds estimation's pose-graph report.
strata_add_module(viewer
  SOURCES
    src/patch_blocks.cpp
    src/csv_table.cpp
    src/run_folder.cpp
    src/base64.cpp
    src/scene_data.cpp
    src/view_page.cpp
    src/svg_plot.cpp
    src/run_report.cpp
  PUBLIC_DEPS strata::mapping strata::data Eigen3::Eigen
  PRIVATE_DEPS strata::estimation nlohmann_json::nlohmann_json
)

# The page's scripts and styles, and three.js itself, are compiled in: pages need no network and
# strata needs no files at run time.
include(cmake/StrataEmbed.cmake)
strata_embed_text(strata_viewer asset_three_js ${STRATA_THREE_JS})
strata_embed_text(strata_viewer asset_orbit_controls_js ${STRATA_THREE_ORBIT_CONTROLS_JS})
foreach(asset error_capture.js viewer.css viewer_map.js viewer_camera.js viewer_overlays.js viewer_ui.js
    viewer_main.js)
  string(REGEX REPLACE "[.]" "_" name "asset_${asset}")
  strata_embed_text(strata_viewer ${name} ${CMAKE_CURRENT_SOURCE_DIR}/assets/${asset})
endforeach()
