#include <strata/data/atomic_file.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_stats.hpp>

#include <png.h>

#include <array>
#include <functional>
#include <unordered_set>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "colormap.hpp"

namespace strata::mapping {
namespace {

template <typename T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

void put_vertex(std::string& out, float x, float y, float z, const detail::Rgb& c) {
  put(out, x);
  put(out, y);
  put(out, z);
  out.append(reinterpret_cast<const char*>(c.data()), 3);
}

void put_face(std::string& out, std::array<std::int32_t, 4> v) {
  put<std::uint8_t>(out, 4);
  for (std::int32_t i : v) put(out, i);
}

void png_write_to_string(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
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
    const float x0 = static_cast<float>(c.x * r) + inset, x1 = static_cast<float>((c.x + 1) * r) - inset;
    const float y0 = static_cast<float>(c.y * r) + inset, y1 = static_cast<float>((c.y + 1) * r) - inset;
    for (const Patch& p : patches) {
      const detail::Rgb colour = detail::height_colour(p.mean, stats.min.z(), stats.max.z());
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
      put_face(face_bytes, {t, t + 1, t + 2, t + 3});          // top
      put_face(face_bytes, {b + 3, b + 2, b + 1, b});          // bottom
      put_face(face_bytes, {b, b + 1, t + 1, t});              // -y side
      put_face(face_bytes, {b + 1, b + 2, t + 2, t + 1});      // +x side
      put_face(face_bytes, {b + 2, b + 3, t + 3, t + 2});      // +y side
      put_face(face_bytes, {b + 3, b, t, t + 3});              // -x side
      next += 8;
    }
  });
  out += face_bytes;
  data::write_file_atomically(path, out);
}

namespace {

// One RGBA pixel per cell over the map's bounds (north up), coloured by `colour` of each cell.
void export_raster(const MlsMap& map, const MapStats& stats, const std::string& path, const char* what,
                   const std::function<bool(CellIndex, PatchRange, detail::Rgb&)>& colour) {
  if (stats.patches == 0) throw std::invalid_argument(std::string(what) + ": the map is empty");
  const double r = map.resolution();
  const CellIndex lo = map.cell_at(stats.min.x() + 0.5 * r, stats.min.y() + 0.5 * r);
  const CellIndex hi = map.cell_at(stats.max.x() - 0.5 * r, stats.max.y() - 0.5 * r);
  const int width = hi.x - lo.x + 1, height = hi.y - lo.y + 1;
  constexpr int kMaxSide = 16384;
  if (width > kMaxSide || height > kMaxSide) {
    throw std::invalid_argument(std::string(what) + ": map is " + std::to_string(width) + " x " +
                                std::to_string(height) + " cells, more than " +
                                std::to_string(kMaxSide) + " a side");
  }
  const auto w = static_cast<std::size_t>(width);
  std::vector<std::uint8_t> rgba(w * static_cast<std::size_t>(height) * 4, 0);
  map.for_each_cell([&](CellIndex c, PatchRange patches) {
    detail::Rgb rgb;
    if (!colour(c, patches, rgb)) return;
    const std::size_t row = static_cast<std::size_t>(hi.y - c.y);  // north up
    std::uint8_t* px = &rgba[(row * w + static_cast<std::size_t>(c.x - lo.x)) * 4];
    px[0] = rgb[0];
    px[1] = rgb[1];
    px[2] = rgb[2];
    px[3] = 255;
  });

  std::string encoded;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(std::string(what) + ": cannot initialise libpng");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(std::string(what) + ": libpng failed encoding " + path);
  }
  png_set_write_fn(png, &encoded, png_write_to_string, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, &rgba[static_cast<std::size_t>(y) * w * 4]);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  data::write_file_atomically(path, encoded);
}

}  // namespace

void export_height_png(const MlsMap& map, const std::string& path) {
  const MapStats stats = compute_stats(map);
  export_raster(map, stats, path, "export_height_png", [&](CellIndex, PatchRange patches, detail::Rgb& rgb) {
    const Patch& top = patches[patches.size() - 1];
    rgb = detail::height_colour(top.mean, stats.min.z(), stats.max.z());
    if (top.is_vertical()) {
      for (auto& v : rgb) v = static_cast<std::uint8_t>(v / 2);
    }
    return true;
  });
}

void export_traversability_png(const MlsMap& map, const TraversabilityMap& layer,
                               const std::string& path, const std::vector<CellIndex>& highlight) {
  std::unordered_set<std::uint64_t> marked;
  for (const CellIndex c : highlight) marked.insert(tile_key({c.x, c.y}));
  export_raster(map, compute_stats(map), path, "export_traversability_png",
                [&](CellIndex c, PatchRange patches, detail::Rgb& rgb) {
                  if (marked.count(tile_key({c.x, c.y}))) {
                    rgb = {30, 60, 255};
                    return true;
                  }
                  const auto t = layer.value({c, patches.size() - 1});
                  if (!t) return false;
                  rgb = detail::traversability_colour(*t);
                  return true;
                });
}

}  // namespace strata::mapping
