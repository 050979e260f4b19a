// strata build-map: logged scans through the mapping pipeline into a map, a trajectory, a pose
// graph and their reports (the work is in build_map/, the configuration in config/).

#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "build_map/build_map_run.hpp"
#include "cli_checks.hpp"
#include "commands.hpp"
#include "config/stack_config.hpp"

namespace strata::apps {
namespace {

struct BuildMapFlags {
  BuildMapOptions options;
  std::string log, threedtk, kitti, pcd, rosbag;
  double resolution = 0.0;
  double base_height = 0.0;  // --base-height, taken when given
  bool print_config = false;
};

void select_source(BuildMapFlags& f) {
  int given = 0;
  const auto take = [&](const std::string& dir, data::SourceFormat format) {
    if (dir.empty()) return;
    ++given;
    f.options.source_dir = dir;
    f.options.format = format;
  };
  take(f.log, data::SourceFormat::scan_log);
  take(f.threedtk, data::SourceFormat::threedtk);
  take(f.kitti, data::SourceFormat::kitti);
  take(f.pcd, data::SourceFormat::pcd_folder);
  take(f.rosbag, data::SourceFormat::rosbag);
  if (given > 1) {
    throw CLI::ParseError("give one of --log, --3dtk, --kitti, --pcd, --rosbag",
                          CLI::ExitCodes::ValidationError);
  }
  if (!f.rosbag.empty()) {
    if (!build_map_reads_rosbags()) {
      throw CLI::ParseError(
          "--rosbag: this strata was built without ROS (install ROS 1 with "
          "scripts/install_deps.sh and rebuild)",
          CLI::ExitCodes::ValidationError);
    }
    const RosbagSourceFlags& b = f.options.rosbag;
    if (b.cloud_topic.empty() == b.scan_topic.empty()) {
      throw CLI::ParseError("--rosbag needs one of --cloud-topic T and --scan-topic T",
                            CLI::ExitCodes::RequiredError);
    }
  }
  if (f.print_config) return;  // prints the configuration, with or without a source
  if (given == 0) {
    throw CLI::ParseError(
        "give one of --log DIR, --3dtk DIR, --kitti DIR, --pcd DIR or --rosbag FILE",
        CLI::ExitCodes::RequiredError);
  }
  if (f.options.out.empty())
    throw CLI::ParseError("--out is required", CLI::ExitCodes::RequiredError);
  if (!f.pcd.empty() && f.options.trajectory.empty()) {
    throw CLI::ParseError("--pcd needs --trajectory FILE.tum", CLI::ExitCodes::RequiredError);
  }
}

void print_result(const BuildMapResult& r) {
  const estimation::PipelineCounts& c = r.counts;
  const std::size_t n = r.scans.size();
  const double pipeline_s =
      c.seconds.total + c.seconds.optimization + c.seconds.refinement + c.seconds.rebuild;
  std::printf("scans: %zu of %zu (%zu skipped), %zu registered, %zu registration failures\n", n,
              r.source_scans, r.skipped.size(), c.registered, c.registration_failures);
  std::printf("loop closures: %zu (%zu tried), optimisations %zu, rebuilds %zu\n", c.loop_closures,
              c.loop_candidates, c.optimizations, c.rebuilds);
  std::printf("points: %zu, patches: %zu\n", c.points, r.patches);
  std::printf(
      "time: %.3f s per scan in the pipeline (registration %.3f, loop closure %.3f), %.1f s in "
      "all\n",
      n ? pipeline_s / static_cast<double>(n) : 0.0,
      n ? c.seconds.registration / static_cast<double>(n) : 0.0,
      n ? c.seconds.loop_closure / static_cast<double>(n) : 0.0, r.wall_seconds);
  if (r.peak_memory_bytes)
    std::printf("peak memory: %.1f MiB\n", static_cast<double>(*r.peak_memory_bytes) / 1048576.0);
  for (const std::string& note : r.notes) std::printf("note: %s\n", note.c_str());
  std::printf("wrote %s (", r.options.out.c_str());
  for (std::size_t k = 0; k < r.written.size(); ++k)
    std::printf("%s%s", k ? ", " : "", r.written[k].c_str());
  std::printf(")\n");
}

void run(BuildMapFlags& f) {
  select_source(f);
  if (f.print_config) {
    std::cout << config::print_config(build_map_effective_config(f.options));
    return;
  }
  const BuildMapResult r = run_build_map(f.options);
  print_result(r);
  if (r.interrupted) {
    throw std::runtime_error(
        "interrupted by " + r.signal + " after " + std::to_string(r.scans.size()) + " of " +
        std::to_string(r.source_scans) + " scans; wrote the outputs for those to " + r.options.out);
  }
}

}  // namespace

void add_build_map(CLI::App& app) {
  auto f = std::make_shared<BuildMapFlags>();
  CLI::App* cmd = app.add_subcommand(
      "build-map", "Localize logged scans (MCL, registration, loop closures) and build the map");
  cmd->add_option("--log", f->log, "strata scan log folder (strata sim drive writes one)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--3dtk", f->threedtk, "3DTK folder: scanNNN.3d with scanNNN.pose")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--kitti", f->kitti, "KITTI Velodyne folder: .bin scans, poses, calib.txt")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--pcd", f->pcd, "Folder of .pcd scans (with --trajectory)")
      ->check(CLI::ExistingDirectory);
  auto* pcd = cmd->get_option("--pcd");
  cmd->add_option("--trajectory", f->options.trajectory,
                  "TUM file: one T_world_sensor per PCD scan")
      ->check(CLI::ExistingFile)
      ->needs(pcd);
  auto* rosbag = cmd->add_option("--rosbag", f->rosbag,
                                 "ROS 1 bag (with --cloud-topic or --scan-topic; poses from "
                                 "--odom-topic or the bag's tf)")
                     ->check(CLI::ExistingFile);
  RosbagSourceFlags& b = f->options.rosbag;
  cmd->add_option("--cloud-topic", b.cloud_topic,
                  "Bag: sensor_msgs/PointCloud2 topic, one scan a message")
      ->needs(rosbag);
  cmd->add_option("--scan-topic", b.scan_topic,
                  "Bag: sensor_msgs/LaserScan lines of a tilting laser, assembled into 3D scans "
                  "(a scan per gap or per repeated tilt sweep)")
      ->needs(rosbag);
  cmd->add_option("--odom-topic", b.odom_topic,
                  "Bag: nav_msgs/Odometry topic (default: tf odom -> base)")
      ->needs(rosbag);
  cmd->add_option("--odom-frame", b.odom_frame, "Bag: odometry frame in tf")
      ->capture_default_str()
      ->needs(rosbag);
  cmd->add_option("--base-frame", b.base_frame,
                  "Bag: robot base frame (default: the odometry's child frame, or base_link)")
      ->needs(rosbag);
  cmd->add_option("--sensor-frame", b.sensor_frame,
                  "Bag, lines: frame of the assembled scans (default: the base)")
      ->needs(rosbag);
  cmd->add_option("--max-line-gap", b.max_line_gap,
                  "Bag, lines: a longer pause between lines starts a scan [s]")
      ->capture_default_str()
      ->check(positive_number())
      ->needs(rosbag);
  auto* base_height = cmd->add_option("--base-height", f->base_height,
                                      "Bag: base origin above the ground [m], for MCL (default: tf "
                                      "base_footprint -> base, if any)")
                          ->needs(rosbag);
  cmd->add_option("--out", f->options.out, "Output folder");
  cmd->add_option("--resolution", f->resolution,
                  "Cell size [m] (default: the configuration's, 0.1)")
      ->check(positive_number());
  cmd->add_option("--config", f->options.config,
                  "YAML file overriding parameters (see --print-config)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--no-register", f->options.no_register,
                "Insert every scan at its source pose (or MCL's)");
  cmd->add_flag("--no-loops", f->options.no_loops, "No loop-closure search");
  cmd->add_flag("--force", f->options.force, "Replace the run an --out folder already holds");
  cmd->add_flag(
      "--print-config", f->print_config,
      "Print the configuration the run would use (with a source: its settings) as YAML, and exit");
  auto* resolution = cmd->get_option("--resolution");
  cmd->callback([f, resolution, base_height] {
    if (resolution->count() > 0) f->options.resolution = f->resolution;
    if (base_height->count() > 0) f->options.rosbag.base_height = f->base_height;
    run(*f);
  });
}

}  // namespace strata::apps
