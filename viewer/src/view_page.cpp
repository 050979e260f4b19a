#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/viewer/view_page.hpp>

#include "assets.hpp"
#include "html_text.hpp"
#include "scene_data.hpp"

namespace strata::viewer {
namespace {

std::string script(const std::string& code) { return "<script>\n" + code + "\n</script>\n"; }

ViewParts parts(const ViewContent& content, const ViewParams& params, const char* layout) {
  if (!content.map) throw std::invalid_argument("view_html: no map given");
  if (const std::string e = validate(params); !e.empty())
    throw std::invalid_argument("view_html: " + e);
  ViewParts p;
  // The error capture first, so that it sees everything after it.
  p.head = script(detail::asset_error_capture_js()) + "<style>\n" + detail::asset_viewer_css() +
           "</style>\n";
  p.body = std::string("<div id=\"strata-view\" class=\"strata-view ") + layout + "\"></div>\n" +
           "<script type=\"application/json\" id=\"strata-data\">" +
           detail::scene_json(content, params) + "</script>\n" + script(detail::asset_three_js()) +
           script(detail::asset_orbit_controls_js()) + script(detail::asset_viewer_map_js()) +
           script(detail::asset_viewer_camera_js()) + script(detail::asset_viewer_overlays_js()) +
           script(detail::asset_viewer_ui_js()) + script(detail::asset_viewer_main_js()) +
           script(
               "strataViewer.start(document.getElementById('strata-view'), "
               "JSON.parse(document.getElementById('strata-data').textContent));");
  return p;
}

}  // namespace

std::string validate(const ViewParams& p) {
  if (const std::string e = validate(p.blocks); !e.empty()) return e;
  if (const std::string e = mapping::validate(p.traversability); !e.empty()) return e;
  if (p.coarse_budget == 0) return "coarse_budget must be > 0 boxes";
  if (p.colouring != "height" && p.colouring != "traversability" && p.colouring != "variance" &&
      p.colouring != "state") {
    return "colouring must be height, traversability, variance or state, got '" + p.colouring + "'";
  }
  return {};
}

ViewParts view_parts(const ViewContent& content, const ViewParams& params) {
  return parts(content, params, "embedded");
}

std::string view_html(const ViewContent& content, const ViewParams& params) {
  const ViewParts p = parts(content, params, "full");
  const std::string title = content.title.empty() ? "MLS map" : content.title;
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>strata "
         "view: " +
         detail::html_escape(title) + "</title>\n" + p.head + "</head><body style=\"margin:0\">\n" +
         p.body + "</body></html>\n";
}

void write_view(const std::string& path, const ViewContent& content, const ViewParams& params) {
  data::write_file_atomically(path, view_html(content, params));
}

}  // namespace strata::viewer
