#include <cmath>
#include <strata/mapping/neighbours.hpp>

namespace strata::mapping {

std::optional<int> closest_level(PatchRange patches, float z, float tolerance) {
  std::optional<int> best;
  float best_dz = tolerance;
  for (int i = 0; i < patches.size(); ++i) {
    const float dz = std::abs(patches[i].mean - z);
    if (dz <= best_dz) {
      best_dz = dz;
      best = i;
    }
  }
  return best;
}

std::optional<int> neighbour_in(const MlsMap& map, const Patch& p, CellIndex other) {
  return closest_level(map.patches(other), p.mean,
                       static_cast<float>(map.params().max_neighbour_dz));
}

std::array<std::optional<PatchRef>, 8> neighbours8(const MlsMap& map, PatchRef ref) {
  std::array<std::optional<PatchRef>, 8> out;
  const PatchRange own = map.patches(ref.cell);
  if (ref.index < 0 || ref.index >= own.size()) return out;
  const Patch& p = own[ref.index];
  for (std::size_t k = 0; k < kNeighbourOffsets.size(); ++k) {
    const CellIndex c{ref.cell.x + kNeighbourOffsets[k][0], ref.cell.y + kNeighbourOffsets[k][1]};
    if (const auto i = neighbour_in(map, p, c)) out[k] = PatchRef{c, *i};
  }
  return out;
}

int neighbour_count(const MlsMap& map, PatchRef ref) {
  int n = 0;
  for (const auto& nb : neighbours8(map, ref)) n += nb.has_value();
  return n;
}

}  // namespace strata::mapping
