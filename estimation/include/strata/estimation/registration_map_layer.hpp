#pragma once
/// @file What scan-to-map registration matches against (DESIGN.md 7): the wall line of every
/// vertical patch, a layer derived from the MLS map and kept current from its deltas, and the
/// map's surface samples near the robot for the coarse stage.

#include <Eigen/Core>
#include <cstdint>
#include <strata/mapping/map_layer.hpp>
#include <strata/mapping/mls_map.hpp>
#include <unordered_map>
#include <vector>

namespace strata::estimation {

/// A vertical patch with the wall it belongs to: the vertical plane through `q` with horizontal
/// unit normal `n`, valid over [bottom, top]. Where the ground the wall stands on is mapped on
/// one side, `n` points there, the side it was seen from, and points on the far face of a thin
/// wall (seen for the first time through a door) are not measured against it.
struct WallLine {
  float bottom = 0.0f, top = 0.0f;              ///< [m]
  Eigen::Vector2d q = Eigen::Vector2d::Zero();  ///< A point of the wall line [m].
  Eigen::Vector2d n = Eigen::Vector2d::UnitX();
  bool seen_side_known = false;  ///< Otherwise points on either side are measured against it.

  bool operator==(const WallLine& o) const {
    return bottom == o.bottom && top == o.top && q == o.q && n == o.n &&
           seen_side_known == o.seen_side_known;
  }
};

/// The wall lines of a map: one for every vertical patch that has at least two overlapping
/// vertical patches not facing the other way within `wall_search_cells` cells, lying on a line
/// with it (a corner or a pillar gives no line and no wall residual); and where a wall ends at
/// open ground along a grid axis (it runs on behind the cell for 3 cells and ground follows
/// ahead: a door jamb), a line for its end face, across the wall, seen from the opening. Walls
/// are known to the map's resolution only; a layer's walls change when the ground beside them
/// does.
///
/// And the slab tops: a vertical patch at most mapping::kThinPatchDepth deep whose 8 neighbours
/// all have their tops level with its own (within mapping::kLevelTops) is a surface at its top, as
/// traversability judges it (DESIGN.md section 3): a deck or a ramp's plank, seen from above and
/// below, is one vertical patch per cell. A wall's top is not: its mapped top is only the highest
/// point seen of it, and inside a wall three cells thick every neighbour is level with it.
class RegistrationMapLayer final : public mapping::MapLayer {
 public:
  /// An empty layer (revision 0); the first update computes it.
  explicit RegistrationMapLayer(int wall_search_cells = 2);
  /// The layer of `map`, computed in full.
  RegistrationMapLayer(const mapping::MlsMap& map, int wall_search_cells = 2);

  /// Refits the walls of the cells within wall_search_cells of the touched ones (a full
  /// recomputation when the delta does not follow this layer's revision).
  void update(const mapping::MlsMap& map, const mapping::MapDelta& delta) override;
  std::uint64_t revision() const override { return revision_; }

  int wall_search_cells() const { return radius_; }
  /// The wall lines of the vertical patches of a cell, lowest first; nullptr when it has none.
  const std::vector<WallLine>* walls(mapping::CellIndex cell) const;
  std::size_t wall_count() const;
  /// The slab tops of a cell [m], lowest first; nullptr when it has none.
  const std::vector<float>* slab_tops(mapping::CellIndex cell) const;
  /// Same walls in every cell (revisions may differ).
  bool operator==(const RegistrationMapLayer& other) const;

 private:
  void recompute(const mapping::MlsMap& map);
  void refit(const mapping::MlsMap& map, mapping::CellIndex cell);

  int radius_;
  std::uint64_t revision_ = 0;
  std::unordered_map<std::uint64_t, std::vector<WallLine>> walls_;
  std::unordered_map<std::uint64_t, std::vector<float>> slab_tops_;
};

/// Points on the map's surfaces in the cells whose centres lie within `radius` [m] of `centre`
/// (x, y): the top of each horizontal patch, vertical patches every cell size from top to
/// bottom. The target cloud of the coarse stage of scan-to-map registration.
std::vector<Eigen::Vector3f> surface_samples(const mapping::MlsMap& map,
                                             const Eigen::Vector2d& centre, double radius);

}  // namespace strata::estimation
