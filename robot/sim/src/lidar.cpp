#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <strata/robot/scan_assembler.hpp>
#include <strata/sim/lidar.hpp>

#include "noise.hpp"

namespace strata::sim {

std::vector<float> simulate_ranges(const RayCaster& world, const robot::RobotModel& model,
                                   const std::vector<robot::LineCommand>& lines,
                                   const Eigen::Isometry3d& T_world_base, const LidarParams& p) {
  const robot::LaserSpec& laser = model.laser();
  const std::vector<Eigen::Vector3f> beams = robot::beam_directions(laser);
  const std::size_t n = beams.size();
  std::vector<float> ranges(lines.size() * n);
  auto do_line = [&](std::size_t l) {
    const Eigen::Isometry3d T_world_laser =
        T_world_base * model.T_base_laser(lines[l].pan, lines[l].tilt);
    const Eigen::Matrix3f R = T_world_laser.linear().cast<float>();
    const Eigen::Vector3f origin = T_world_laser.translation().cast<float>();
    Eigen::Vector3f dirs[512];
    float* out = ranges.data() + l * n;
    for (std::size_t start = 0; start < n; start += 512) {
      const std::size_t count = std::min<std::size_t>(512, n - start);
      for (std::size_t i = 0; i < count; ++i) dirs[i] = R * beams[start + i];
      world.cast_fan(origin, dirs, count, 0.0f, static_cast<float>(laser.max_range), out + start);
    }
    if (p.noise && (laser.noise_stddev > 0.0 || laser.noise_mean != 0.0)) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(out[i])) continue;
        const double e =
            laser.noise_mean + laser.noise_stddev * detail::gaussian(p.seed, l * n + i);
        out[i] = static_cast<float>(out[i] + e);
      }
    }
  };
  if (p.parallel) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, lines.size(), 4),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t l = r.begin(); l != r.end(); ++l) do_line(l);
                      });
  } else {
    for (std::size_t l = 0; l < lines.size(); ++l) do_line(l);
  }
  return ranges;
}

data::Scan simulate_scan(const RayCaster& world, const robot::RobotModel& model,
                         const std::vector<robot::LineCommand>& lines,
                         const Eigen::Isometry3d& T_world_base, const LidarParams& p,
                         double stamp) {
  const std::vector<float> ranges = simulate_ranges(world, model, lines, T_world_base, p);
  const std::size_t n = static_cast<std::size_t>(model.laser().samples);
  robot::ScanAssembler assembler(model);
  std::vector<float> line(n);
  for (std::size_t l = 0; l < lines.size(); ++l) {
    std::copy(ranges.begin() + static_cast<std::ptrdiff_t>(l * n),
              ranges.begin() + static_cast<std::ptrdiff_t>((l + 1) * n), line.begin());
    assembler.add_line(lines[l], line);
  }
  return assembler.finish(T_world_base, stamp);
}

}  // namespace strata::sim
