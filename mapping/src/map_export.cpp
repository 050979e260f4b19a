#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/mapping/colour_scale.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_stats.hpp>
#include <vector>

#include "picture/bitmap_font.hpp"
#include "picture/map_picture.hpp"

namespace strata::mapping {
namespace {

template <typename T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

void put_vertex(std::string& out, float x, float y, float z, const Rgb& c) {
  put(out, x);
  put(out, y);
  put(out, z);
  out.append(reinterpret_cast<const char*>(c.data()), 3);
}

void put_face(std::string& out, std::array<std::int32_t, 4> v) {
  put<std::uint8_t>(out, 4);
  for (std::int32_t i : v) put(out, i);
}

}  // namespace

void export_ply(const MlsMap& map, const std::string& path, const PlyExportParams& params) {
  const MapStats stats = compute_stats(map);
  const std::size_t vertices = stats.horizontal * 4 + stats.vertical * 8;
  const std::size_t faces = stats.horizontal + stats.vertical * 6;
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment strata MLS map\nelement vertex " +
      std::to_string(vertices) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nelement face " +
      std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string face_bytes;
  const double r = map.resolution();
  const float inset = static_cast<float>(params.quad_shrink);
  std::int32_t next = 0;
  map.for_each_cell([&](CellIndex c, PatchRange patches) {
    const float x0 = static_cast<float>(c.x * r) + inset,
                x1 = static_cast<float>((c.x + 1) * r) - inset;
    const float y0 = static_cast<float>(c.y * r) + inset,
                y1 = static_cast<float>((c.y + 1) * r) - inset;
    for (const Patch& p : patches) {
      const Rgb colour = height_colour(p.mean, stats.min.z(), stats.max.z());
      const float top = p.mean;
      put_vertex(out, x0, y0, top, colour);
      put_vertex(out, x1, y0, top, colour);
      put_vertex(out, x1, y1, top, colour);
      put_vertex(out, x0, y1, top, colour);
      if (!p.is_vertical()) {
        put_face(face_bytes, {next, next + 1, next + 2, next + 3});
        next += 4;
        continue;
      }
      const float bottom = p.bottom();
      put_vertex(out, x0, y0, bottom, colour);
      put_vertex(out, x1, y0, bottom, colour);
      put_vertex(out, x1, y1, bottom, colour);
      put_vertex(out, x0, y1, bottom, colour);
      const std::int32_t t = next, b = next + 4;
      put_face(face_bytes, {t, t + 1, t + 2, t + 3});      // top
      put_face(face_bytes, {b + 3, b + 2, b + 1, b});      // bottom
      put_face(face_bytes, {b, b + 1, t + 1, t});          // -y side
      put_face(face_bytes, {b + 1, b + 2, t + 2, t + 1});  // +x side
      put_face(face_bytes, {b + 2, b + 3, t + 3, t + 2});  // +y side
      put_face(face_bytes, {b + 3, b, t, t + 3});          // -x side
      next += 8;
    }
  });
  out += face_bytes;
  data::write_file_atomically(path, out);
}

namespace {

using picture::Legend;
using picture::LegendEntry;
using picture::MapPicture;

constexpr Rgb kNoPatch{235, 235, 235};
constexpr Rgb kBlack{0, 0, 0};

std::string title_or(const PngParams& params, const char* fallback) {
  return params.title.empty() ? fallback : params.title;
}

Rgb darker(Rgb c) {
  for (auto& v : c) v = static_cast<std::uint8_t>(v / 2);
  return c;
}

}  // namespace

std::string validate(const PngParams& p) {
  if (p.min_long_side < 1 || p.min_long_side > 16384) {
    return "min_long_side must be in [1, 16384] px, got " + std::to_string(p.min_long_side);
  }
  return {};
}

void export_height_png(const MlsMap& map, const std::string& path, const PngParams& params) {
  const MapStats stats = compute_stats(map);
  const double lo = stats.min.z(), hi = stats.max.z();
  Legend legend;
  legend.title = "height of the top [m]";
  legend.scale = [lo, hi](double v) { return height_colour(v, lo, hi); };
  legend.lo = lo;
  legend.hi = hi;
  legend.entries = {{LegendEntry::Kind::swatch, darker(height_colour(0.5 * (lo + hi), lo, hi)),
                     "vertical (darker)"},
                    {LegendEntry::Kind::swatch, kNoPatch, "no patch"}};
  MapPicture picture(map, stats, params, "export_height_png",
                     title_or(params, "Height of the highest patch"), std::move(legend));
  map.for_each_cell([&](CellIndex c, PatchRange patches) {
    const Patch& top = patches[patches.size() - 1];
    const Rgb rgb = height_colour(top.mean, lo, hi);
    picture.fill_cell(c, top.is_vertical() ? darker(rgb) : rgb);
  });
  picture.write(path);
}

void export_traversability_png(const MlsMap& map, const TraversabilityMap& layer,
                               const std::string& path, const std::vector<CellIndex>& highlight,
                               const PngParams& params) {
  Legend legend;
  legend.title = "traversability t";
  legend.scale = [](double t) { return traversability_colour(t); };
  legend.format = [](double t) {
    if (t <= 0.0) return std::string("0 not traversable");
    if (t >= 1.0) return std::string("1 free");
    char b[16];
    std::snprintf(b, sizeof b, "%.2f", t);
    return std::string(b);
  };
  legend.entries = {{LegendEntry::Kind::swatch, kNoValueColour, "not judged"},
                    {LegendEntry::Kind::swatch, kNoPatch, "no patch"}};
  if (!highlight.empty())
    legend.entries.push_back({LegendEntry::Kind::swatch, {255, 255, 255}, "path"});
  MapPicture picture(map, compute_stats(map), params, "export_traversability_png",
                     title_or(params, "Traversability of the highest patch"), std::move(legend));
  map.for_each_cell([&](CellIndex c, PatchRange patches) {
    const auto t = layer.value({c, patches.size() - 1});
    picture.fill_cell(c, t ? traversability_colour(*t) : kNoValueColour);
  });
  // The path white with a black outline: visible on every colour of viridis.
  for (const CellIndex c : highlight) picture.fill_cell(c, kBlack, 1);
  for (const CellIndex c : highlight) picture.fill_cell(c, {255, 255, 255});
  picture.write(path);
}

void export_exploration_png(const MlsMap& map, const ExplorationStateFn& state,
                            const std::string& path, const ExplorationOverlay& overlay,
                            const PngParams& params) {
  if (!state) throw std::invalid_argument("export_exploration_png: no state function given");
  constexpr Rgb kTrajectory{213, 94, 0};  // Okabe-Ito vermillion
  constexpr Rgb kScan{255, 255, 255};
  constexpr Rgb kViewpoint{0, 0, 0};
  Legend legend;
  legend.title = "exploration state";
  legend.entries = {
      {LegendEntry::Kind::swatch, exploration_colour(ExplorationState::explored), "explored"},
      {LegendEntry::Kind::swatch, exploration_colour(ExplorationState::frontier), "frontier"},
      {LegendEntry::Kind::swatch, exploration_colour(ExplorationState::unexplored), "unexplored"},
      {LegendEntry::Kind::swatch, kNoPatch, "no patch (unknown)"}};
  if (!overlay.trajectory.empty())
    legend.entries.push_back({LegendEntry::Kind::line, kTrajectory, "trajectory"});
  if (!overlay.scan_positions.empty())
    legend.entries.push_back({LegendEntry::Kind::dot, kScan, "3D scan"});
  if (!overlay.viewpoints.empty())
    legend.entries.push_back({LegendEntry::Kind::ring, kViewpoint, "viewpoint (in order)"});
  MapPicture picture(map, compute_stats(map), params, "export_exploration_png",
                     title_or(params, "Exploration: explored, frontier and unexplored patches"),
                     std::move(legend));
  map.for_each_cell([&](CellIndex c, PatchRange patches) {
    ExplorationState s = state({c, patches.size() - 1});
    for (int i = 0; i + 1 < patches.size() && s != ExplorationState::frontier; ++i) {
      if (state({c, i}) == ExplorationState::frontier) s = ExplorationState::frontier;
    }
    picture.fill_cell(c, exploration_colour(s));
  });
  picture::Image& image = picture.image();
  const double width = std::max(2.0, std::min(4.0, 0.08 * picture.pixels_per_metre()));
  for (std::size_t i = 0; i + 1 < overlay.trajectory.size(); ++i) {
    const Eigen::Vector2d a = picture.pixel(overlay.trajectory[i].x(), overlay.trajectory[i].y());
    const Eigen::Vector2d b =
        picture.pixel(overlay.trajectory[i + 1].x(), overlay.trajectory[i + 1].y());
    image.line(a.x(), a.y(), b.x(), b.y(), width, kTrajectory);
  }
  for (const Eigen::Vector3d& p : overlay.scan_positions) {
    const Eigen::Vector2d q = picture.pixel(p.x(), p.y());
    image.disc(q.x(), q.y(), width + 3.0, kBlack);
    image.disc(q.x(), q.y(), width + 1.5, kScan);
  }
  for (std::size_t i = 0; i < overlay.viewpoints.size(); ++i) {
    const Eigen::Vector2d q = picture.pixel(overlay.viewpoints[i].x(), overlay.viewpoints[i].y());
    image.disc(q.x(), q.y(), 9.0, kViewpoint);
    image.disc(q.x(), q.y(), 6.0, {255, 255, 255});
    const std::string n = std::to_string(i + 1);
    picture::draw_text(image, static_cast<int>(q.x()) + 11, static_cast<int>(q.y()) - 16, n, 2,
                       kViewpoint);
  }
  picture.write(path);
}

}  // namespace strata::mapping
