#pragma once
// Internal: the texts compiled into the library (viewer/cmake/embed_text.cmake writes them).

#include <string>

namespace strata::viewer::detail {

std::string asset_three_js();            ///< three.js r111, Debian's libjs-three (three.min.js)
std::string asset_orbit_controls_js();   ///< its examples/js/controls/OrbitControls.js
std::string asset_error_capture_js();    ///< viewer/assets/error_capture.js
std::string asset_viewer_css();          ///< viewer/assets/viewer.css
std::string asset_viewer_map_js();       ///< viewer/assets/viewer_map.js
std::string asset_viewer_camera_js();    ///< viewer/assets/viewer_camera.js
std::string asset_viewer_overlays_js();  ///< viewer/assets/viewer_overlays.js
std::string asset_viewer_ui_js();        ///< viewer/assets/viewer_ui.js
std::string asset_viewer_main_js();      ///< viewer/assets/viewer_main.js

}  // namespace strata::viewer::detail
