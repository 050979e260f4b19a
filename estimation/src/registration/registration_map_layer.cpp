#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/estimation/registration_map_layer.hpp>
#include <strata/mapping/cell_region.hpp>
#include <strata/mapping/neighbours.hpp>

namespace strata::estimation {
namespace {

// Largest ratio of the two eigenvalues of the cell centres' spread for them to count as a line.
// A straight wall gives 0 (a diagonal one a little more); an L-shaped corner about 0.3 and
// more.
constexpr double kMaxLineRatio = 0.15;

std::uint64_t cell_key(mapping::CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
         static_cast<std::uint32_t>(c.y);
}

// Ground vertical patch p stands on: a horizontal patch q at or a little below p's bottom (so
// that a roof or a deck a wall rises from elsewhere does not count).
bool ground_of(const mapping::MlsMap& map, const mapping::Patch& q, const mapping::Patch& p) {
  constexpr float kAbove = 0.1f;  // ground this far above the bottom still counts [m]
  const float below = static_cast<float>(map.params().max_neighbour_dz);
  return !q.is_vertical() && q.mean <= p.bottom() + kAbove && q.mean >= p.bottom() - below;
}

// A vertical patch o overlapping p's height span: the same wall, where it stands near p.
bool same_wall(const mapping::Patch& o, const mapping::Patch& p) {
  return o.is_vertical() && o.bottom() <= p.mean && o.mean >= p.bottom();
}

// The side a vertical patch p of cell c was seen from: the mean direction of its 8 neighbours
// holding the ground it stands on (ground_of). Zero when there is none or no clear side (a post
// in the open, a wall whose floor is not mapped).
Eigen::Vector2d seen_side(const mapping::MlsMap& map, mapping::CellIndex c,
                          const mapping::Patch& p) {
  const float gap = static_cast<float>(map.params().gap);
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  for (const auto& o : mapping::kNeighbourOffsets) {
    for (const mapping::Patch& q : map.patches({c.x + o[0], c.y + o[1]})) {
      if (ground_of(map, q, p) && q.mean <= p.mean - gap) {
        f += Eigen::Vector2d(o[0], o[1]).normalized();
        break;
      }
    }
  }
  return f.norm() < 0.5 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(f.normalized());
}

// The side the vertical patches around p (within `radius` cells, overlapping its height span)
// were seen from, where those that know theirs agree; zero otherwise. A face lying on a cell
// boundary fills two cells, and the inner one has no ground beside it (its neighbour on the
// seen side is the face's other cell): without this its line matched points from both sides,
// and the far face of a thin wall, seen for the first time from a door, drew the scan onto the
// near one (indoor.sdf, the divider between the lower rooms: 0.2 m off, seeds 6 and 8).
Eigen::Vector2d side_of_wall_around(const mapping::MlsMap& map, mapping::CellIndex c,
                                    const mapping::Patch& p, int radius) {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const mapping::CellIndex nc{c.x + dx, c.y + dy};
      for (const mapping::Patch& o : map.patches(nc)) {
        if (same_wall(o, p)) {
          f += seen_side(map, nc, o);
          break;
        }
      }
    }
  }
  return f.norm() < 0.5 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(f.normalized());
}

// Whether cell c holds a patch of the same wall as p.
bool wall_at(const mapping::MlsMap& map, mapping::CellIndex c, const mapping::Patch& p) {
  for (const mapping::Patch& q : map.patches(c)) {
    if (same_wall(q, p)) return true;
  }
  return false;
}

// Ground of p in cell c and nothing of its wall there.
bool open_ground(const mapping::MlsMap& map, mapping::CellIndex c, const mapping::Patch& p) {
  if (wall_at(map, c, p)) return false;
  for (const mapping::Patch& q : map.patches(c)) {
    if (ground_of(map, q, p)) return true;
  }
  return false;
}

// The end face of a wall in cell c (vertical patch p), where the wall runs on behind it for
// kEndBehind cells along a grid axis and open ground follows ahead: a door jamb, a wall's end at
// an opening (or a building's outer corner, where it is the other wall's face). Its normal
// points out of the wall, seen from that side; it lies on the cell's centre, as the wall lines
// do. Without it a door gave no constraint along its wall: a jamb cell's vertical patches form an
// L that fits no line, and a scan in a door slid 0.1 m along the corridor (indoor.sdf, the
// upper right room's door from the start 8,6,-1.57, seed 4).
constexpr int kEndBehind = 3;
bool fit_wall_end(const mapping::MlsMap& map, mapping::CellIndex c, const mapping::Patch& p,
                  const Eigen::Vector2i& ahead, WallLine& end) {
  const mapping::CellIndex a{c.x + ahead.x(), c.y + ahead.y()};
  if (!open_ground(map, a, p)) return false;
  // Open across the wall too: a face on a cell boundary leaves its points now in one column,
  // now in the next, and a column's gap beside the wall's other cells is no end (campus.sdf, a
  // building's 8 m west face: an end line 0.65 m short of its corner drew scan after scan 0.1-0.3
  // m along the face, 1 m off in all).
  if (wall_at(map, {a.x + ahead.y(), a.y + ahead.x()}, p) ||
      wall_at(map, {a.x - ahead.y(), a.y - ahead.x()}, p)) {
    return false;
  }
  for (int k = 1; k <= kEndBehind; ++k) {
    if (!wall_at(map, {c.x - k * ahead.x(), c.y - k * ahead.y()}, p)) return false;
  }
  end.bottom = p.bottom();
  end.top = p.mean;
  end.q = map.cell_center(c);
  end.n = ahead.cast<double>();
  end.seen_side_known = true;
  return true;
}

// The wall line of vertical patch p of cell c, fitted to the cell centres of the vertical
// patches around it that overlap its height span and do not face the other way (so the two
// faces of a thin wall stay two lines); false when they lie on no line. The normal points to
// the side the wall was seen from where that is known.
bool fit_wall(const mapping::MlsMap& map, mapping::CellIndex c, const mapping::Patch& p, int radius,
              WallLine& w) {
  Eigen::Vector2d side = seen_side(map, c, p);
  if (side.isZero()) side = side_of_wall_around(map, c, p, radius);
  std::vector<Eigen::Vector2d> centres;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const mapping::CellIndex nc{c.x + dx, c.y + dy};
      for (const mapping::Patch& o : map.patches(nc)) {
        if (same_wall(o, p) && (side.isZero() || seen_side(map, nc, o).dot(side) > -0.5)) {
          centres.push_back(map.cell_center(nc));
          break;
        }
      }
    }
  }
  if (centres.size() < 3) return false;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& x : centres) mean += x;
  mean /= static_cast<double>(centres.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& x : centres) cov += (x - mean) * (x - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  if (!(eig.eigenvalues()[1] > 0.0) ||
      eig.eigenvalues()[0] > kMaxLineRatio * eig.eigenvalues()[1]) {
    return false;
  }
  w.bottom = p.bottom();
  w.top = p.mean;
  w.q = mean;
  w.n = eig.eigenvectors().col(0).normalized();
  w.seen_side_known = !side.isZero();
  if (w.n.dot(side) < 0.0) w.n = -w.n;
  return true;
}

// A thin vertical patch whose 8 neighbours all lie level with it. (The neighbour is the patch
// whose top is closest, so a cell with any top that near has a level neighbour.)
bool is_slab_top(const mapping::MlsMap& map, const mapping::PatchRef& ref) {
  const mapping::Patch& p = map.patches(ref.cell)[ref.index];
  if (p.depth > mapping::kThinPatchDepth) return false;
  for (const auto& nb : mapping::neighbours8(map, ref)) {
    if (!nb || std::abs(map.patches(nb->cell)[nb->index].mean - p.mean) > mapping::kLevelTops) {
      return false;
    }
  }
  return true;
}

}  // namespace

RegistrationMapLayer::RegistrationMapLayer(int wall_search_cells) : radius_(wall_search_cells) {
  if (wall_search_cells < 0 || wall_search_cells > 10) {
    throw std::invalid_argument("RegistrationMapLayer: wall_search_cells must be in [0, 10]");
  }
}

RegistrationMapLayer::RegistrationMapLayer(const mapping::MlsMap& map, int wall_search_cells)
    : RegistrationMapLayer(wall_search_cells) {
  recompute(map);
}

void RegistrationMapLayer::refit(const mapping::MlsMap& map, mapping::CellIndex cell) {
  std::vector<WallLine> lines;
  std::vector<float> tops;
  const mapping::PatchRange patches = map.patches(cell);
  for (int i = 0; i < patches.size(); ++i) {
    const mapping::Patch& p = patches[i];
    if (!p.is_vertical()) continue;
    WallLine w;
    if (fit_wall(map, cell, p, radius_, w)) lines.push_back(w);
    for (const Eigen::Vector2i& ahead : {Eigen::Vector2i(1, 0), Eigen::Vector2i(-1, 0),
                                         Eigen::Vector2i(0, 1), Eigen::Vector2i(0, -1)}) {
      if (fit_wall_end(map, cell, p, ahead, w)) lines.push_back(w);
    }
    if (is_slab_top(map, {cell, i})) tops.push_back(p.mean);
  }
  if (lines.empty()) {
    walls_.erase(cell_key(cell));
  } else {
    walls_[cell_key(cell)] = std::move(lines);
  }
  if (tops.empty()) {
    slab_tops_.erase(cell_key(cell));
  } else {
    slab_tops_[cell_key(cell)] = std::move(tops);
  }
}

void RegistrationMapLayer::recompute(const mapping::MlsMap& map) {
  walls_.clear();
  slab_tops_.clear();
  map.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange patches) {
    for (const mapping::Patch& p : patches) {
      if (p.is_vertical()) {
        refit(map, c);
        break;
      }
    }
  });
  revision_ = map.revision();
}

void RegistrationMapLayer::update(const mapping::MlsMap& map, const mapping::MapDelta& delta) {
  if (!delta.follows(revision_) || delta.revision != map.revision()) {
    recompute(map);
    return;
  }
  // A wall line depends on the vertical patches within radius_ of its cell (and the sides of
  // those on the ground next to them), a wall's end on the kEndBehind cells behind it.
  const int reach = std::max(radius_ + 1, kEndBehind);
  for (const mapping::CellIndex c : mapping::dilate_cells(delta.cells, reach)) refit(map, c);
  revision_ = map.revision();
}

const std::vector<WallLine>* RegistrationMapLayer::walls(mapping::CellIndex cell) const {
  const auto it = walls_.find(cell_key(cell));
  return it == walls_.end() ? nullptr : &it->second;
}

const std::vector<float>* RegistrationMapLayer::slab_tops(mapping::CellIndex cell) const {
  const auto it = slab_tops_.find(cell_key(cell));
  return it == slab_tops_.end() ? nullptr : &it->second;
}

std::size_t RegistrationMapLayer::wall_count() const {
  std::size_t n = 0;
  for (const auto& [key, lines] : walls_) n += lines.size();
  return n;
}

bool RegistrationMapLayer::operator==(const RegistrationMapLayer& o) const {
  return radius_ == o.radius_ && walls_ == o.walls_ && slab_tops_ == o.slab_tops_;
}

std::vector<Eigen::Vector3f> surface_samples(const mapping::MlsMap& map,
                                             const Eigen::Vector2d& centre, double radius) {
  std::vector<Eigen::Vector3f> cloud;
  const auto step = static_cast<float>(map.resolution());
  const double r2 = radius * radius;
  const mapping::CellIndex lo = map.cell_at(centre.x() - radius, centre.y() - radius);
  const mapping::CellIndex hi = map.cell_at(centre.x() + radius, centre.y() + radius);
  const int log2 = map.tile_log2();
  const int size = map.tile_size();
  for (int ty = lo.y >> log2; ty <= hi.y >> log2; ++ty) {
    for (int tx = lo.x >> log2; tx <= hi.x >> log2; ++tx) {
      const mapping::Tile* tile = map.find_tile({tx, ty});
      if (!tile) continue;
      for (int local = 0; local < tile->cell_count(); ++local) {
        const mapping::PatchRange patches = tile->patches(local);
        if (patches.empty()) continue;
        const Eigen::Vector2d xy =
            map.cell_center({tx * size + (local & (size - 1)), ty * size + (local >> log2)});
        if ((xy - centre).squaredNorm() > r2) continue;
        const auto x = static_cast<float>(xy.x()), y = static_cast<float>(xy.y());
        for (const mapping::Patch& p : patches) {
          if (!p.is_vertical()) {
            cloud.emplace_back(x, y, p.mean);
            continue;
          }
          for (float z = p.mean; z >= p.bottom(); z -= step) cloud.emplace_back(x, y, z);
        }
      }
    }
  }
  return cloud;
}

}  // namespace strata::estimation
