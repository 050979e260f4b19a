// strata map info: the figures of a saved map.

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/mapping/map_stats.hpp>
#include <strata/mapping/patch.hpp>
#include <string>

#include "commands.hpp"

namespace strata::apps {

void add_map_info(CLI::App& map) {
  struct Options {
    std::string file;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      map.add_subcommand("info", "Print the cells, patches, bounds and memory of a map");
  cmd->add_option("file", o->file, "Map file (.mls)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", o->json, "Print JSON instead of text");
  cmd->callback([o] {
    const mapping::MlsMap m = mapping::load_map(o->file);
    const mapping::MapStats s = mapping::compute_stats(m);
    const double per_patch = s.patches ? static_cast<double>(s.memory_bytes) / s.patches : 0.0;
    if (o->json) {
      nlohmann::json j = {{"file", o->file},
                          {"resolution", m.resolution()},
                          {"tile_size", m.tile_size()},
                          {"tiles", s.tiles},
                          {"cells", s.cells},
                          {"patches", s.patches},
                          {"horizontal", s.horizontal},
                          {"vertical", s.vertical},
                          {"multi_level_cells", s.multi_level_cells},
                          {"bounds_min", {s.min.x(), s.min.y(), s.min.z()}},
                          {"bounds_max", {s.max.x(), s.max.y(), s.max.z()}},
                          {"memory_bytes", s.memory_bytes},
                          {"bytes_per_patch_record", sizeof(mapping::Patch)},
                          {"bytes_per_patch_in_memory", per_patch}};
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("file: %s\n", o->file.c_str());
    std::printf("resolution: %g m, tile size: %d cells, tiles: %zu\n", m.resolution(),
                m.tile_size(), s.tiles);
    std::printf("cells: %zu (with more than one patch: %zu)\n", s.cells, s.multi_level_cells);
    std::printf("patches: %zu\n", s.patches);
    std::printf("horizontal: %zu\nvertical: %zu\n", s.horizontal, s.vertical);
    std::printf("bounds: x [%.2f, %.2f] y [%.2f, %.2f] z [%.2f, %.2f] m\n", s.min.x(), s.max.x(),
                s.min.y(), s.max.y(), s.min.z(), s.max.z());
    std::printf("memory: %.2f MiB (%.1f bytes per patch, %zu per patch record)\n",
                s.memory_bytes / 1048576.0, per_patch, sizeof(mapping::Patch));
  });
}

}  // namespace strata::apps
