// strata view: the 3D view of a map or of a run folder as one self-contained HTML file.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <strata/mapping/map_file.hpp>
#include <strata/viewer/run_folder.hpp>
#include <strata/viewer/view_page.hpp>
#include <string>

#include "cli_checks.hpp"
#include "commands.hpp"

namespace strata::apps {

void add_view(CLI::App& app) {
  struct Options {
    std::string input, out;
    viewer::ViewParams params;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Write a 3D view of a map or a run as one HTML file that opens from disk");
  cmd->add_option("input", o->input, "Map file (.mls) or run folder (build-map or explore output)")
      ->required();
  cmd->add_option("--out", o->out, "HTML output")->required();
  cmd->add_option("--colour", o->params.colouring,
                  "Colouring it opens with: height, traversability, variance or state")
      ->check(CLI::IsMember({"height", "traversability", "variance", "state"}))
      ->capture_default_str();
  cmd->add_option("--merge-tolerance", o->params.blocks.height_tolerance,
                  "Flat areas whose tops differ less than this [m] are drawn as one box")
      ->check(non_negative_number())
      ->capture_default_str();
  cmd->callback([o] {
    namespace fs = std::filesystem;
    std::optional<viewer::RunData> run;
    std::optional<mapping::MlsMap> map;
    viewer::ViewContent content;
    if (fs::is_directory(o->input)) {
      run = viewer::read_run(o->input);
      content.map = &run->map;
      content.run = &*run;
      content.title = fs::path(o->input).lexically_normal().filename().string();
      if (content.title.empty() || content.title == ".")
        content.title = fs::absolute(o->input).lexically_normal().parent_path().filename().string();
    } else if (fs::exists(o->input)) {
      map = mapping::load_map(o->input);
      content.map = &*map;
      content.title = fs::path(o->input).filename().string();
    } else {
      throw std::invalid_argument(o->input + ": no such map file or run folder");
    }
    std::error_code ec;
    if (fs::exists(o->out) && fs::equivalent(o->out, o->input, ec)) {
      throw std::invalid_argument("--out " + o->out +
                                  " is the map it would show: give another file");
    }
    viewer::write_view(o->out, content, o->params);
    std::printf("wrote %s (%zu patches, %.1f MB)\n", o->out.c_str(), content.map->patch_count(),
                static_cast<double>(fs::file_size(o->out)) / 1e6);
  });
}

}  // namespace strata::apps
