#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <strata/mapping/cell_region.hpp>
#include <unordered_set>

namespace strata::mapping {
namespace {

// Largest bounding box filled densely; beyond it (cells spread over kilometres) a hash set.
constexpr std::int64_t kMaxDenseCells = std::int64_t{1} << 24;

std::uint64_t key(std::int32_t x, std::int32_t y) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 32) |
         static_cast<std::uint32_t>(x);
}

std::vector<CellIndex> dilate_sparse(const std::vector<CellIndex>& cells, int r) {
  std::unordered_set<std::uint64_t> seen;
  for (const CellIndex c : cells) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) seen.insert(key(c.x + dx, c.y + dy));
    }
  }
  std::vector<CellIndex> out;
  out.reserve(seen.size());
  for (const std::uint64_t k : seen) {
    out.push_back({static_cast<std::int32_t>(static_cast<std::uint32_t>(k)),
                   static_cast<std::int32_t>(static_cast<std::uint32_t>(k >> 32))});
  }
  std::sort(out.begin(), out.end(),
            [](CellIndex a, CellIndex b) { return a.y < b.y || (a.y == b.y && a.x < b.x); });
  return out;
}

}  // namespace

std::vector<CellIndex> dilate_cells(const std::vector<CellIndex>& cells, int radius) {
  if (radius < 0) throw std::invalid_argument("dilate_cells: radius must be >= 0");
  if (cells.empty()) return {};
  std::int64_t x0 = cells[0].x, x1 = x0, y0 = cells[0].y, y1 = y0;
  for (const CellIndex c : cells) {
    x0 = std::min<std::int64_t>(x0, c.x);
    x1 = std::max<std::int64_t>(x1, c.x);
    y0 = std::min<std::int64_t>(y0, c.y);
    y1 = std::max<std::int64_t>(y1, c.y);
  }
  x0 -= radius;
  y0 -= radius;
  x1 += radius;
  y1 += radius;
  const std::int64_t w = x1 - x0 + 1, h = y1 - y0 + 1;
  if (w * h > kMaxDenseCells) return dilate_sparse(cells, radius);
  // Separable: mark, grow along x (a running count of marks in the window), then along y.
  std::vector<std::uint8_t> mark(static_cast<std::size_t>(w * h), 0), row(mark.size(), 0);
  for (const CellIndex c : cells) mark[static_cast<std::size_t>((c.y - y0) * w + (c.x - x0))] = 1;
  auto grow = [radius](const std::uint8_t* in, std::uint8_t* out, std::int64_t n,
                       std::int64_t stride) {
    int count = 0;
    for (std::int64_t i = 0; i < n + radius; ++i) {
      if (i < n) count += in[i * stride];
      if (i - 2 * radius - 1 >= 0) count -= in[(i - 2 * radius - 1) * stride];
      const std::int64_t at = i - radius;
      if (at >= 0 && at < n) out[at * stride] = count > 0;
    }
  };
  for (std::int64_t y = 0; y < h; ++y)
    grow(&mark[static_cast<std::size_t>(y * w)], &row[static_cast<std::size_t>(y * w)], w, 1);
  for (std::int64_t x = 0; x < w; ++x)
    grow(&row[static_cast<std::size_t>(x)], &mark[static_cast<std::size_t>(x)], h, w);
  std::vector<CellIndex> out;
  for (std::int64_t y = 0; y < h; ++y) {
    for (std::int64_t x = 0; x < w; ++x) {
      if (mark[static_cast<std::size_t>(y * w + x)]) {
        out.push_back({static_cast<std::int32_t>(x + x0), static_cast<std::int32_t>(y + y0)});
      }
    }
  }
  return out;
}

}  // namespace strata::mapping
