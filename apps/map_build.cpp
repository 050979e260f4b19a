// strata map build: insert scans at their poses into a new MLS map and save it.

#include <strata/data/analytic_scene.hpp>
#include <strata/data/threedtk_reader.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/mapping/map_stats.hpp>

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.hpp"

namespace strata::apps {
namespace {

struct BuildOptions {
  std::string threedtk_dir;
  bool synthetic = false;
  std::string poses = "initial";
  std::string frames_dir;
  std::string out;
  std::string ply;
  std::string png;
  double resolution = mapping::MlsParams{}.resolution;
  int tile_size = mapping::MlsParams{}.tile_size;
  double min_range = -1.0;  // < 0: the source's own default
  double max_range = -1.0;
};

void run_build(const BuildOptions& o) {
  mapping::MlsParams mp;
  mp.resolution = o.resolution;
  mp.tile_size = o.tile_size;
  mapping::MlsMap map(mp);
  mapping::InsertParams ip;

  std::vector<data::Scan> scans;
  const auto t_read = std::chrono::steady_clock::now();
  if (o.synthetic) {
    // An analytic room scanned with the paper's tilting-laser pattern: always available.
    const data::TiltScanPattern pattern;
    const auto directions = data::tilt_scan_directions(pattern);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.6);
    scans.push_back(data::simulate_scan(data::demo_room_scene(), pose, directions,
                                        pattern.max_range, 0.01, 7));
    ip.min_range = 0.1;
    ip.max_range = pattern.max_range;
  } else {
    if (o.poses != "initial" && o.poses != "frames") {
      throw std::invalid_argument("--poses must be 'initial' or 'frames', got '" + o.poses + "'");
    }
    const auto source = o.poses == "frames" ? data::ThreeDtkPoseSource::last_frame
                                            : data::ThreeDtkPoseSource::initial_pose;
    const std::vector<int> indices = data::list_3dtk_scans(o.threedtk_dir);
    if (indices.empty()) throw std::runtime_error("no scanNNN.3d files in " + o.threedtk_dir);
    for (int i : indices) scans.push_back(data::read_3dtk_scan(o.threedtk_dir, i, source, o.frames_dir));
    ip.min_range = data::kThreeDtkMinRange;
    ip.max_range = data::kThreeDtkMaxRange;
  }
  if (o.min_range >= 0.0) ip.min_range = o.min_range;
  if (o.max_range >= 0.0) ip.max_range = o.max_range;

  const auto t_insert = std::chrono::steady_clock::now();
  mapping::InsertStats total;
  for (const data::Scan& s : scans) {
    const mapping::InsertStats st = mapping::insert_scan(map, s, ip);
    total.inserted += st.inserted;
    total.dropped_nonfinite += st.dropped_nonfinite;
    total.dropped_range += st.dropped_range;
    total.dropped_cell_full += st.dropped_cell_full;
  }
  const auto t_done = std::chrono::steady_clock::now();
  map.shrink_to_fit();
  mapping::save_map(o.out, map);
  if (!o.ply.empty()) mapping::export_ply(map, o.ply);
  if (!o.png.empty()) mapping::export_height_png(map, o.png);

  const double read_s = std::chrono::duration<double>(t_insert - t_read).count();
  const double insert_s = std::chrono::duration<double>(t_done - t_insert).count();
  std::printf("scans: %zu\n", scans.size());
  std::printf("points inserted: %zu (dropped: %zu non-finite, %zu out of range [%g, %g) m, %zu in full cells)\n",
              total.inserted, total.dropped_nonfinite, total.dropped_range, ip.min_range,
              ip.max_range, total.dropped_cell_full);
  std::printf("patches: %zu\n", map.patch_count());
  std::printf("time: read %.3f s, insert %.4f s (%.1f M points/s)\n", read_s, insert_s,
              insert_s > 0 ? total.inserted / insert_s * 1e-6 : 0.0);
  std::printf("wrote %s\n", o.out.c_str());
}

}  // namespace

void add_map_build(CLI::App& map) {
  auto o = std::make_shared<BuildOptions>();
  CLI::App* cmd = map.add_subcommand("build", "Build an MLS map from scans at their poses");
  auto* src = cmd->add_option("--3dtk", o->threedtk_dir, "3DTK folder with scanNNN.3d + .pose")
                  ->check(CLI::ExistingDirectory);
  auto* syn = cmd->add_flag("--synthetic", o->synthetic,
                            "Scan an analytic room with the tilting-laser pattern instead");
  src->excludes(syn);
  cmd->add_option("--poses", o->poses, "3DTK poses: 'initial' (.pose) or 'frames' (last line of .frames)")
      ->capture_default_str();
  cmd->add_option("--frames-dir", o->frames_dir, "Folder of the .frames files (default: the scan folder)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o->out, "Output map (.mls)")->required();
  cmd->add_option("--ply", o->ply, "Also export a PLY mesh");
  cmd->add_option("--png", o->png, "Also export a top-down height PNG");
  cmd->add_option("--resolution", o->resolution, "Cell size [m]")->capture_default_str();
  cmd->add_option("--tile-size", o->tile_size, "Cells per tile side (power of two)")->capture_default_str();
  cmd->add_option("--min-range", o->min_range, "Drop closer points [m] (3DTK default 0.48)");
  cmd->add_option("--max-range", o->max_range, "Drop points this far or farther [m] (3DTK default 32.76)");
  cmd->callback([o, src, syn] {
    if (src->count() == 0 && syn->count() == 0) {
      throw std::invalid_argument("map build: give --3dtk DIR or --synthetic");
    }
    run_build(*o);
  });
}

}  // namespace strata::apps
