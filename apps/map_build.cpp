// strata map build: insert scans at their poses into a new MLS map and save it.

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <strata/data/analytic_scene.hpp>
#include <strata/data/scan_source.hpp>
#include <strata/data/threedtk_reader.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/mapping/map_stats.hpp>
#include <string>

#include "cli_checks.hpp"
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

  // The synthetic room is one scan in memory; 3DTK scans are read one at a time.
  std::vector<data::Scan> synthetic;
  std::unique_ptr<data::ScanSource> source;
  if (o.synthetic) {
    // An analytic room scanned with the paper's tilting-laser pattern: always available.
    const data::TiltScanPattern pattern;
    const auto directions = data::tilt_scan_directions(pattern);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.6);
    synthetic.push_back(
        data::simulate_scan(data::demo_room_scene(), pose, directions, pattern.max_range, 0.01, 7));
    ip.min_range = 0.1;
    ip.max_range = pattern.max_range;
  } else {
    if (o.poses != "initial" && o.poses != "frames") {
      throw std::invalid_argument("--poses must be 'initial' or 'frames', got '" + o.poses + "'");
    }
    data::ThreeDtkSourceOptions so;
    so.poses = o.poses == "frames" ? data::ThreeDtkPoseSource::last_frame
                                   : data::ThreeDtkPoseSource::initial_pose;
    so.frames_dir = o.frames_dir;
    source = data::open_3dtk_folder(o.threedtk_dir, so);
    ip.min_range = source->info().sensor.min_range;
    ip.max_range = source->info().sensor.max_range;
  }
  if (o.min_range >= 0.0) ip.min_range = o.min_range;
  if (o.max_range >= 0.0) ip.max_range = o.max_range;

  const std::size_t count = source ? source->size() : synthetic.size();
  double read_s = 0.0, insert_s = 0.0;
  mapping::InsertStats total;
  for (std::size_t i = 0; i < count; ++i) {
    const auto t_read = std::chrono::steady_clock::now();
    const data::Scan s = source ? source->read(i).scan : synthetic[i];
    const auto t_insert = std::chrono::steady_clock::now();
    const mapping::InsertStats st = mapping::insert_scan(map, s, ip);
    insert_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_insert).count();
    read_s += std::chrono::duration<double>(t_insert - t_read).count();
    total.inserted += st.inserted;
    total.dropped_nonfinite += st.dropped_nonfinite;
    total.dropped_range += st.dropped_range;
    total.dropped_cell_full += st.dropped_cell_full;
  }
  map.shrink_to_fit();
  mapping::save_map(o.out, map);
  if (!o.ply.empty()) mapping::export_ply(map, o.ply);
  if (!o.png.empty()) mapping::export_height_png(map, o.png);

  std::printf("scans: %zu\n", count);
  std::printf(
      "points inserted: %zu (dropped: %zu non-finite, %zu out of range [%g, %g) m, %zu in full "
      "cells)\n",
      total.inserted, total.dropped_nonfinite, total.dropped_range, ip.min_range, ip.max_range,
      total.dropped_cell_full);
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
  cmd->add_option("--poses", o->poses,
                  "3DTK poses: 'initial' (.pose) or 'frames' (last line of .frames)")
      ->capture_default_str();
  cmd->add_option("--frames-dir", o->frames_dir,
                  "Folder of the .frames files (default: the scan folder)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o->out, "Output map (.mls)")->required();
  cmd->add_option("--ply", o->ply, "Also export a PLY mesh");
  cmd->add_option("--png", o->png, "Also export a top-down height PNG");
  cmd->add_option("--resolution", o->resolution, "Cell size [m]")->capture_default_str();
  cmd->add_option("--tile-size", o->tile_size, "Cells per tile side (power of two)")
      ->capture_default_str();
  cmd->add_option("--min-range", o->min_range, "Drop closer points [m] (3DTK default 0.48)")
      ->check(non_negative_number());
  cmd->add_option("--max-range", o->max_range,
                  "Drop points this far or farther [m] (3DTK default 32.76)")
      ->check(positive_number());
  cmd->callback([o, src, syn] {
    if (src->count() == 0 && syn->count() == 0) {
      throw CLI::ParseError("map build: give --3dtk DIR or --synthetic",
                            CLI::ExitCodes::RequiredError);
    }
    run_build(*o);
  });
}

}  // namespace strata::apps
