#pragma once
// Internal: the data of the 3D view page, as the JSON its script reads.

#include <strata/viewer/view_page.hpp>
#include <string>

namespace strata::viewer::detail {

/// The page's data as JSON text that is safe inside <script type="application/json"> (no '<').
/// Boxes travel as base64 typed arrays, one per field (see scene_data.cpp for the layout).
std::string scene_json(const ViewContent& content, const ViewParams& params);

}  // namespace strata::viewer::detail
