#pragma once
// The subcommands of the strata program. Each registers itself on its parent and runs through
// the callback it sets; errors are thrown and reported as one line by main().

#include <CLI/CLI.hpp>

namespace strata::apps {

void add_map_build(CLI::App& map);
void add_map_info(CLI::App& map);
void add_map_export(CLI::App& map);
void add_report(CLI::App& app);

}  // namespace strata::apps
