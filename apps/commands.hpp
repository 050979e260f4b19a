#pragma once
// The subcommands of the strata program. Each registers itself on its parent and runs through
// the callback it sets; errors are thrown and reported as one line by main().

#include <CLI/CLI.hpp>

namespace strata::apps {

void add_map_build(CLI::App& map);
void add_map_info(CLI::App& map);
void add_map_export(CLI::App& map);
void add_report(CLI::App& app);
void add_robot(CLI::App& app);
void add_sim(CLI::App& app);
void add_plan(CLI::App& app);
void add_register(CLI::App& app);
void add_view(CLI::App& app);
void add_build_map(CLI::App& app);
void add_explore(CLI::App& app);

/// Exit code a command asks for when it ran but its answer is negative (e.g. plan: no path).
int& exit_code();

}  // namespace strata::apps
