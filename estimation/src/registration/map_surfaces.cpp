#include "map_surfaces.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace strata::estimation::detail {
namespace {

// Largest ratio of the two eigenvalues of the cell centres' spread for them to count as a line.
// A straight wall gives 0 (a diagonal one a little more); an L-shaped corner about 0.3 and
// more.
constexpr double kMaxLineRatio = 0.15;

void sample_surfaces(const mapping::MlsMap& map, std::vector<Eigen::Vector3f>& cloud) {
  const auto step = static_cast<float>(map.resolution());
  map.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange patches) {
    const Eigen::Vector2d xy = map.cell_center(c);
    for (const mapping::Patch& p : patches) {
      if (!p.is_vertical()) {
        cloud.emplace_back(static_cast<float>(xy.x()), static_cast<float>(xy.y()), p.mean);
        continue;
      }
      for (float z = p.mean; z >= p.bottom(); z -= step) {
        cloud.emplace_back(static_cast<float>(xy.x()), static_cast<float>(xy.y()), z);
      }
    }
  });
}

}  // namespace

MapSurfaces map_surfaces(const mapping::MlsMap& map, int radius_cells) {
  MapSurfaces out;
  sample_surfaces(map, out.cloud);
  map.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange patches) {
    for (const mapping::Patch& p : patches) {
      if (!p.is_vertical()) continue;
      // Cell centres of the vertical patches around p that overlap its height span.
      std::vector<Eigen::Vector2d> centres;
      for (int dy = -radius_cells; dy <= radius_cells; ++dy) {
        for (int dx = -radius_cells; dx <= radius_cells; ++dx) {
          const mapping::CellIndex nc{c.x + dx, c.y + dy};
          for (const mapping::Patch& o : map.patches(nc)) {
            if (o.is_vertical() && o.bottom() <= p.mean && o.mean >= p.bottom()) {
              centres.push_back(map.cell_center(nc));
              break;
            }
          }
        }
      }
      if (centres.size() < 3) continue;
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const auto& x : centres) mean += x;
      mean /= static_cast<double>(centres.size());
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (const auto& x : centres) cov += (x - mean) * (x - mean).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
      if (!(eig.eigenvalues()[1] > 0.0) ||
          eig.eigenvalues()[0] > kMaxLineRatio * eig.eigenvalues()[1]) {
        continue;
      }
      Wall w;
      w.bottom = p.bottom();
      w.top = p.mean;
      w.q = mean;
      w.n = eig.eigenvectors().col(0).normalized();
      out.walls[cell_key(c)].push_back(w);
    }
  });
  return out;
}

}  // namespace strata::estimation::detail
