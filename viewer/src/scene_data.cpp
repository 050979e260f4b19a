#include "scene_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <strata/mapping/colour_scale.hpp>
#include <strata/mapping/map_stats.hpp>

#include "base64.hpp"

namespace strata::viewer::detail {
namespace {

using nlohmann::json;

/// Value ranges the page's quantized arrays refer to.
struct Ranges {
  mapping::CellIndex origin;
  double z_lo = 0, z_hi = 1;      // tops and bottoms, 16 bits over this
  double top_lo = 0, top_hi = 1;  // the height colour scale
  double lv_lo = -6, lv_hi = -5;  // log10 variance, 8 bits over this
};

Ranges ranges_of(const mapping::MlsMap& map, const std::vector<Block>& blocks) {
  Ranges r;
  const auto tb = *map.tile_bounds();
  r.origin = {tb.min.x * map.tile_size(), tb.min.y * map.tile_size()};
  const std::int64_t span_x = static_cast<std::int64_t>(tb.max.x - tb.min.x + 1) * map.tile_size();
  const std::int64_t span_y = static_cast<std::int64_t>(tb.max.y - tb.min.y + 1) * map.tile_size();
  if (span_x > 65536 || span_y > 65536) {
    throw std::invalid_argument("view_html: the map spans " + std::to_string(span_x) + " x " +
                                std::to_string(span_y) + " cells, more than 65536 a side");
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double zl = kInf, zh = -kInf, tl = kInf, th = -kInf, vl = kInf, vh = -kInf;
  for (const Block& b : blocks) {
    zl = std::min(zl, static_cast<double>(b.bottom));
    zh = std::max(zh, static_cast<double>(b.top));
    tl = std::min(tl, static_cast<double>(b.top));
    th = std::max(th, static_cast<double>(b.top));
    const double lv = std::log10(std::max(static_cast<double>(b.variance), 1e-12));
    vl = std::min(vl, lv);
    vh = std::max(vh, lv);
  }
  r.z_lo = zl;
  r.z_hi = zh > zl ? zh : zl + 1.0;
  r.top_lo = tl;
  r.top_hi = th > tl ? th : tl + 1.0;
  r.lv_lo = vh - vl > 1e-3 ? vl : vl - 0.5;
  r.lv_hi = vh - vl > 1e-3 ? vh : vh + 0.5;
  return r;
}

std::uint16_t quantize16(double v, double lo, double hi) {
  return static_cast<std::uint16_t>(
      std::lround(std::clamp((v - lo) / (hi - lo), 0.0, 1.0) * 65535.0));
}

std::uint8_t quantize8(double v, double lo, double hi, double top) {
  return static_cast<std::uint8_t>(std::lround(std::clamp((v - lo) / (hi - lo), 0.0, 1.0) * top));
}

// One level of boxes, struct of arrays: x, y (uint16, cells from the origin), w, h (uint8),
// top, bottom (uint16 over z), then one byte per colouring: height (over the top range),
// traversability (t * 250, 255 unknown), variance (log10 over its range, 0..254) and
// state | vertical << 2.
json level_json(const std::vector<Block>& blocks, const Ranges& r, const char* name,
                double tolerance) {
  std::vector<std::uint16_t> x, y, top, bottom;
  std::vector<std::uint8_t> w, h, ch, ct, cv, cs;
  for (const Block& b : blocks) {
    x.push_back(static_cast<std::uint16_t>(b.x0 - r.origin.x));
    y.push_back(static_cast<std::uint16_t>(b.y0 - r.origin.y));
    w.push_back(static_cast<std::uint8_t>(b.w));
    h.push_back(static_cast<std::uint8_t>(b.h));
    top.push_back(quantize16(b.top, r.z_lo, r.z_hi));
    bottom.push_back(quantize16(b.bottom, r.z_lo, r.z_hi));
    ch.push_back(quantize8(b.top, r.top_lo, r.top_hi, 255.0));
    ct.push_back(b.traversability < 0.0f ? 255 : quantize8(b.traversability, 0.0, 1.0, 250.0));
    cv.push_back(quantize8(std::log10(std::max(static_cast<double>(b.variance), 1e-12)), r.lv_lo,
                           r.lv_hi, 254.0));
    cs.push_back(static_cast<std::uint8_t>(static_cast<int>(b.state) | (b.vertical ? 4 : 0)));
  }
  return {{"name", name},
          {"tolerance", tolerance},
          {"count", blocks.size()},
          {"x", base64_of(x)},
          {"y", base64_of(y)},
          {"w", base64_of(w)},
          {"h", base64_of(h)},
          {"top", base64_of(top)},
          {"bottom", base64_of(bottom)},
          {"height", base64_of(ch)},
          {"traversability", base64_of(ct)},
          {"variance", base64_of(cv)},
          {"state", base64_of(cs)}};
}

/// 256 RGB entries per colouring, indexed by the byte the level stores.
json scales_json() {
  std::vector<std::uint8_t> height, trav, var, state;
  auto add = [](std::vector<std::uint8_t>& v, mapping::Rgb c) {
    v.insert(v.end(), c.begin(), c.end());
  };
  for (int b = 0; b < 256; ++b) {
    add(height, mapping::height_colour(b / 255.0, 0.0, 1.0));
    add(trav, b <= 250 ? mapping::traversability_colour(b / 250.0) : mapping::kNoValueColour);
    add(var, mapping::magma(std::min(b, 254) / 254.0));
    add(state, b <= 2 ? mapping::exploration_colour(static_cast<mapping::ExplorationState>(b))
                      : mapping::kNoValueColour);
  }
  return {{"height", base64_of(height)},
          {"traversability", base64_of(trav)},
          {"variance", base64_of(var)},
          {"state", base64_of(state)}};
}

double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

json poses_json(const data::Trajectory& t) {
  json a = json::array();
  for (const data::StampedPose& p : t.poses) {
    const Eigen::Matrix3d R = p.orientation.toRotationMatrix();
    a.push_back(mm(p.position.x()));
    a.push_back(mm(p.position.y()));
    a.push_back(mm(p.position.z()));
    a.push_back(mm(std::atan2(R(1, 0), R(0, 0))));
  }
  return a;
}

json run_json(const RunData& run) {
  json j = {{"dir", run.dir}};
  if (run.trajectory) j["trajectory"] = poses_json(*run.trajectory);
  if (run.ground_truth) j["ground_truth"] = poses_json(*run.ground_truth);
  j["decisions"] = json::array();
  for (const Decision& d : run.decisions) {
    j["decisions"].push_back({{"decision", d.decision},
                              {"scan", d.scan},
                              {"x", mm(d.viewpoint.x())},
                              {"y", mm(d.viewpoint.y())},
                              {"z", mm(d.viewpoint.z())},
                              {"gain", d.gain},
                              {"cost", d.cost},
                              {"utility", d.utility},
                              {"candidates", d.candidates},
                              {"seconds", d.seconds}});
  }
  j["paths"] = json::array();
  for (const PlannedPath& p : run.paths) {
    json pts = json::array();
    for (const Eigen::Vector3d& w : p.waypoints) {
      pts.push_back(mm(w.x()));
      pts.push_back(mm(w.y()));
      pts.push_back(mm(w.z()));
    }
    j["paths"].push_back({{"decision", p.decision}, {"points", pts}});
  }
  return j;
}

/// The coarse level: tolerances raised until the boxes fit the budget (or stop shrinking).
std::vector<Block> coarse_blocks(const mapping::MlsMap& map, const PatchAttributes& a,
                                 const ViewParams& params, double& tolerance) {
  BlockParams p = params.blocks;
  p.traversability_tolerance = std::max(p.traversability_tolerance, 0.2);
  p.log_variance_tolerance = std::max(p.log_variance_tolerance, 2.3);
  p.height_tolerance = std::max(4.0 * p.height_tolerance, 0.08);
  std::vector<Block> blocks = make_blocks(map, a, p);
  for (int i = 0; i < 6 && blocks.size() > params.coarse_budget; ++i) {
    p.height_tolerance *= 2.0;
    p.traversability_tolerance = std::min(1.0, 1.5 * p.traversability_tolerance);
    std::vector<Block> next = make_blocks(map, a, p);
    if (next.size() >= blocks.size()) break;
    blocks = std::move(next);
  }
  tolerance = p.height_tolerance;
  return blocks;
}

}  // namespace

std::string scene_json(const ViewContent& content, const ViewParams& params) {
  const mapping::MlsMap& map = *content.map;
  mapping::TraversabilityMap computed;
  const mapping::TraversabilityMap* trav = content.traversability;
  if (!trav && map.patch_count() > 0) {
    computed = mapping::compute_traversability(map, params.traversability);
    trav = &computed;
  }
  PatchAttributes attributes{trav, content.state};
  const std::vector<Block> fine = make_blocks(map, attributes, params.blocks);
  const mapping::MapStats stats = mapping::compute_stats(map);
  json j = {
      {"format", 1},
      {"title", content.title},
      {"resolution", map.resolution()},
      {"stats",
       {{"patches", stats.patches},
        {"cells", stats.cells},
        {"vertical", stats.vertical},
        {"multi_level_cells", stats.multi_level_cells},
        {"tiles", stats.tiles}}},
      {"has", {{"traversability", trav != nullptr}, {"state", static_cast<bool>(content.state)}}},
      {"colouring", params.colouring},
      {"scales", scales_json()},
      {"levels", json::array()}};
  if (!fine.empty()) {
    const Ranges r = ranges_of(map, fine);
    j["origin"] = {r.origin.x, r.origin.y};
    j["bounds"] = {stats.min.x(), stats.min.y(), stats.min.z(),
                   stats.max.x(), stats.max.y(), stats.max.z()};
    j["z"] = {r.z_lo, r.z_hi};
    j["height"] = {r.top_lo, r.top_hi};
    j["variance"] = {r.lv_lo, r.lv_hi};
    j["levels"].push_back(level_json(fine, r, "detail", params.blocks.height_tolerance));
    if (fine.size() > params.coarse_above) {
      double tolerance = 0.0;
      const std::vector<Block> coarse = coarse_blocks(map, attributes, params, tolerance);
      j["levels"].push_back(level_json(coarse, r, "coarse", tolerance));
    }
  }
  if (content.run) j["run"] = run_json(*content.run);
  // '<' occurs only inside JSON strings, where \u003c means the same; without it a title could
  // end the <script> element early ("</script>") or change how HTML parses it ("<!--").
  std::string text;
  for (const char c : j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) {
    if (c == '<') {
      text += "\\u003c";
    } else {
      text += c;
    }
  }
  return text;
}

}  // namespace strata::viewer::detail
