// strata map export: PLY mesh and PNG raster of a saved map.

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_file.hpp>
#include <string>

#include "commands.hpp"

namespace strata::apps {

void add_map_export(CLI::App& map) {
  struct Options {
    std::string file, ply, png, traversability;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = map.add_subcommand("export", "Export a map as PLY mesh and/or PNG raster");
  cmd->add_option("file", o->file, "Map file (.mls)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--ply", o->ply, "PLY output: quads for horizontal patches, boxes for vertical");
  cmd->add_option("--png", o->png, "PNG output: top-down height, one pixel per cell");
  cmd->add_option("--traversability", o->traversability,
                  "PNG output: traversability of each cell's highest patch (red 0 to green 1)");
  cmd->callback([o] {
    if (o->ply.empty() && o->png.empty() && o->traversability.empty()) {
      throw std::invalid_argument(
          "map export: give --ply OUT.ply, --png OUT.png and/or --traversability OUT.png");
    }
    const mapping::MlsMap m = mapping::load_map(o->file);
    if (!o->ply.empty()) {
      mapping::export_ply(m, o->ply);
      std::printf("wrote %s\n", o->ply.c_str());
    }
    if (!o->png.empty()) {
      mapping::export_height_png(m, o->png);
      std::printf("wrote %s\n", o->png.c_str());
    }
    if (!o->traversability.empty()) {
      mapping::export_traversability_png(m, mapping::compute_traversability(m), o->traversability);
      std::printf("wrote %s\n", o->traversability.c_str());
    }
  });
}

}  // namespace strata::apps
