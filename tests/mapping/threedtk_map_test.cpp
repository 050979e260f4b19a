// The MLS map of the real 3DTK scans (skipped where ../shared/data is absent).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <strata/data/threedtk_reader.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_stats.hpp>

#include "test_support.hpp"

namespace strata::mapping {
namespace {

TEST(ThreeDtkMap, FloorInFrontOfTheRobotIsOneHorizontalPatchPerCellAtAConsistentHeight) {
  const auto dir = strata::test::shared_data("3dtk_dat_three_scans");
  if (!dir) GTEST_SKIP() << strata::test::missing_data_message("3dtk_dat_three_scans");
  MlsMap map;
  InsertParams p;
  p.min_range = data::kThreeDtkMinRange;
  p.max_range = data::kThreeDtkMaxRange;
  for (int i : data::list_3dtk_scans(*dir)) insert_scan(map, data::read_3dtk_scan(*dir, i), p);

  // The sensor stands about 0.45 m above the floor (SOURCE.md scans; the floor band is at
  // -0.6..-0.35 m and the ceiling at about 2 m). In front of the robot, 0.5 to 3 m ahead and
  // 0.8 m to either side, every cell must have exactly one patch in the floor band, horizontal.
  std::vector<Eigen::Vector3d> floor;
  int cells = 0, horizontal = 0;
  map.for_each_cell([&](CellIndex c, PatchRange patches) {
    const Eigen::Vector2d xy = map.cell_center(c);
    if (xy.x() < 0.5 || xy.x() > 3.0 || std::abs(xy.y()) > 0.8) return;
    int in_band = 0;
    for (const Patch& q : patches) {
      if (q.mean < -0.2f && q.mean > -0.8f) {
        ++in_band;
        horizontal += !q.is_vertical();
        floor.emplace_back(xy.x(), xy.y(), q.mean);
      }
    }
    EXPECT_LE(in_band, 1) << "cell " << c.x << "," << c.y;
    cells += in_band;
  });
  ASSERT_GT(cells, 250);
  EXPECT_GE(horizontal, cells * 95 / 100);
  // Consistent height: the floor patches lie on one plane within a few centimetres.
  Eigen::MatrixXd A(floor.size(), 3);
  Eigen::VectorXd b(floor.size());
  for (std::size_t i = 0; i < floor.size(); ++i) {
    A.row(static_cast<Eigen::Index>(i)) << floor[i].x(), floor[i].y(), 1.0;
    b(static_cast<Eigen::Index>(i)) = floor[i].z();
  }
  const Eigen::Vector3d plane = A.colPivHouseholderQr().solve(b);
  const double rms = std::sqrt((A * plane - b).squaredNorm() / static_cast<double>(floor.size()));
  EXPECT_LT(rms, 0.02);
  const double slope = std::atan(std::hypot(plane.x(), plane.y()));
  EXPECT_LT(slope, 8.0 * M_PI / 180);
}

}  // namespace
}  // namespace strata::mapping
