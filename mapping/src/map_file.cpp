#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <set>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/mapping/map_range.hpp>
#include <vector>

namespace strata::mapping {
namespace {

constexpr char kMagic[8] = {'S', 'T', 'R', 'A', 'T', 'M', 'L', 'S'};
constexpr std::size_t kHeaderBytes = 64;
constexpr std::size_t kPatchBytes = 16;
constexpr std::size_t kTileHeaderBytes = 12;

template <typename T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // the host is little-endian (x86-64, aarch64)
  out.append(b, sizeof(T));
}

std::uint32_t crc32_of(const char* data, std::size_t n) {
  uLong crc = crc32(0L, Z_NULL, 0);
  while (n > 0) {
    const uInt chunk = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data), chunk);
    data += chunk;
    n -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

// Bounds-checked little-endian reader that names the offset of whatever is wrong.
class Reader {
 public:
  Reader(const std::string& bytes, const std::string& name) : b_(bytes), name_(name) {}
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void need(std::size_t n, const char* what) const {
    if (pos_ + n > b_.size() - 4 || b_.size() < 4) {
      throw data::ParseError::at_offset(name_, pos_,
                                        std::string("file is truncated: it ends inside ") + what);
    }
  }
  const char* here() const { return b_.data() + pos_; }
  void skip(std::size_t n) { pos_ += n; }
  std::size_t pos() const { return pos_; }
  [[noreturn]] void fail(const std::string& why, std::size_t at) const {
    throw data::ParseError::at_offset(name_, at, why);
  }

 private:
  const std::string& b_;
  const std::string& name_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string encode_map(const MlsMap& map) {
  const MlsParams& p = map.params();
  std::string out;
  out.reserve(kHeaderBytes + map.tile_count() * (kTileHeaderBytes + 4096) +
              map.patch_count() * kPatchBytes + 4);
  out.append(kMagic, sizeof kMagic);
  put<std::uint32_t>(out, kMapFormatVersion);
  put<std::uint32_t>(out, kHeaderBytes);
  put<double>(out, p.resolution);
  put<double>(out, p.gap);
  put<double>(out, p.vertical_threshold);
  put<double>(out, p.max_neighbour_dz);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(p.tile_size));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(map.tile_count()));
  put<std::uint64_t>(out, map.patch_count());

  // Tiles in key order so that equal maps give equal files.
  std::vector<std::pair<std::uint64_t, const Tile*>> tiles;
  map.for_each_tile([&](TileIndex t, const Tile& tile) { tiles.emplace_back(tile_key(t), &tile); });
  std::sort(tiles.begin(), tiles.end());
  for (const auto& [key, tile] : tiles) {
    const TileIndex t = tile_from_key(key);
    put<std::int32_t>(out, t.x);
    put<std::int32_t>(out, t.y);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(tile->total_patches()));
    for (int c = 0; c < tile->cell_count(); ++c) {
      out.push_back(static_cast<char>(tile->patch_count(c)));
    }
    for (int c = 0; c < tile->cell_count(); ++c) {
      for (const Patch& q : tile->patches(c)) {
        put<float>(out, q.mean);
        put<float>(out, q.variance);
        put<float>(out, q.depth);
        put<std::int16_t>(out, q.last_entropy_mnat);
        put<std::uint8_t>(out, q.count);
        put<std::uint8_t>(out, q.state);
      }
    }
  }
  put<std::uint32_t>(out, crc32_of(out.data(), out.size()));
  return out;
}

MlsMap decode_map(const std::string& bytes, const std::string& name) {
  if (bytes.size() < kHeaderBytes + 4) {
    throw data::ParseError::at_offset(
        name, bytes.size(),
        "file is truncated: " + std::to_string(bytes.size()) + " bytes is less than a .mls header");
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw data::ParseError::at_offset(name, 0, "not a strata .mls map (wrong magic)");
  }
  Reader r(bytes, name);
  r.skip(sizeof kMagic);
  const auto version = r.get<std::uint32_t>("the header");
  if (version != kMapFormatVersion) {
    r.fail("unsupported .mls format version " + std::to_string(version) +
               " (this build reads version " + std::to_string(kMapFormatVersion) + ")",
           8);
  }
  if (r.get<std::uint32_t>("the header") != kHeaderBytes) r.fail("wrong header size", 12);
  MlsParams p;
  p.resolution = r.get<double>("the header");
  p.gap = r.get<double>("the header");
  p.vertical_threshold = r.get<double>("the header");
  p.max_neighbour_dz = r.get<double>("the header");
  const auto tile_size = r.get<std::uint32_t>("the header");
  const auto tile_count = r.get<std::uint32_t>("the header");
  const auto patch_count = r.get<std::uint64_t>("the header");

  // The checksum first: it catches flipped bits anywhere, and the checks below then only ever
  // see bytes that are as written (or written by a broken writer).
  const std::uint32_t stored = [&] {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + bytes.size() - 4, 4);
    return v;
  }();
  if (crc32_of(bytes.data(), bytes.size() - 4) != stored) {
    r.fail("checksum mismatch: the file is truncated or corrupt", bytes.size() - 4);
  }
  p.tile_size = tile_size > 1024 ? 0 : static_cast<int>(tile_size);
  const std::string problem = validate(p);
  if (!problem.empty()) r.fail("bad map parameters: " + problem, 16);

  MlsMap map(p);
  const int cells = p.tile_size * p.tile_size;
  std::set<std::uint64_t> seen;
  std::vector<Patch> cell;
  std::uint64_t total = 0;
  for (std::uint32_t k = 0; k < tile_count; ++k) {
    const std::size_t tile_at = r.pos();
    const TileIndex t{r.get<std::int32_t>("a tile header"), r.get<std::int32_t>("a tile header")};
    const auto n = r.get<std::uint32_t>("a tile header");
    if (!seen.insert(tile_key(t)).second) r.fail("tile stored twice", tile_at);
    // Cells beyond +-kMaxCell overflow the cell and tile arithmetic of every user of the map.
    const std::int64_t lo = -std::int64_t{kMaxCell}, hi = std::int64_t{kMaxCell} - p.tile_size;
    const std::int64_t x0 = std::int64_t{t.x} * p.tile_size, y0 = std::int64_t{t.y} * p.tile_size;
    if (x0 < lo || x0 > hi || y0 < lo || y0 > hi) {
      r.fail("tile (" + std::to_string(t.x) + ", " + std::to_string(t.y) +
                 ") lies beyond the map's range of +-2^30 cells",
             tile_at);
    }
    r.need(static_cast<std::size_t>(cells), "a tile's cell counts");
    const auto* counts = reinterpret_cast<const std::uint8_t*>(r.here());
    std::uint64_t sum = 0;
    for (int c = 0; c < cells; ++c) sum += counts[c];
    if (sum != n) r.fail("tile's cell counts do not add up to its patch count", tile_at);
    r.skip(static_cast<std::size_t>(cells));
    r.need(static_cast<std::size_t>(n) * kPatchBytes, "a tile's patches");
    Tile& tile = map.tile(t);
    for (int c = 0; c < cells; ++c) {
      cell.clear();
      for (int i = 0; i < counts[c]; ++i) {
        const std::size_t at = r.pos();
        Patch q;
        q.mean = r.get<float>("a patch");
        q.variance = r.get<float>("a patch");
        q.depth = r.get<float>("a patch");
        q.last_entropy_mnat = r.get<std::int16_t>("a patch");
        q.count = r.get<std::uint8_t>("a patch");
        q.state = r.get<std::uint8_t>("a patch");
        if (!std::isfinite(q.mean) || !(q.variance > 0.0f) || !std::isfinite(q.variance) ||
            !(q.depth >= 0.0f) || !std::isfinite(q.depth)) {
          r.fail("patch with non-finite or negative values", at);
        }
        // Insertion keeps every point within kMaxAbsCoordinate (its default bound).
        if (!(std::abs(q.mean) <= kMaxAbsCoordinate) || !(q.depth <= 2.0 * kMaxAbsCoordinate))
          r.fail("patch beyond +-1e6 m in height", at);
        if (!cell.empty() && !(cell.back().mean < q.bottom())) {
          r.fail("patches of a cell overlap or are not sorted by height", at);
        }
        cell.push_back(q);
      }
      if (!cell.empty()) {
        tile.set_patches(c, cell.data(), static_cast<int>(cell.size()));
        map.note_heights(cell.front().bottom(), cell.back().mean);
      }
    }
    total += n;
  }
  if (total != patch_count) r.fail("header patch count does not match the tiles", 56);
  if (r.pos() != bytes.size() - 4) r.fail("unexpected bytes after the last tile", r.pos());
  map.shrink_to_fit();
  map.raise_revision();  // a loaded map is a change from the empty map it started as
  return map;
}

void save_map(const std::string& path, const MlsMap& map) {
  data::write_file_atomically(path, encode_map(map));
}

MlsMap load_map(const std::string& path) {
  // /dev/zero, a pipe or a folder: read_file would read until memory ran out, or fail vaguely.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw data::ParseError::in_file(path, "not a regular file");
  }
  return decode_map(data::read_file(path), path);
}

}  // namespace strata::mapping
