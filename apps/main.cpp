// strata: one program, one file per subcommand (see commands.hpp).

#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"strata: multi-level surface maps, exploration and localization for ground robots"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("strata 0.1.0"));
  CLI::App* map = app.add_subcommand("map", "Build, inspect and export MLS maps");
  map->require_subcommand(1);
  strata::apps::add_map_build(*map);
  strata::apps::add_map_info(*map);
  strata::apps::add_map_export(*map);
  strata::apps::add_report(app);
  strata::apps::add_robot(app);
  strata::apps::add_sim(app);
  strata::apps::add_plan(app);
  strata::apps::add_register(app);
  strata::apps::add_view(app);
  strata::apps::add_build_map(app);
  strata::apps::add_explore(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, as every other error; --help gives the usage.
    std::cerr << "strata: error: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "strata: error: out of memory (a parameter or an input asks for more than "
                 "this machine has)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "strata: error: " << e.what() << "\n";
    return 1;
  }
  return strata::apps::exit_code();
}

int& strata::apps::exit_code() {
  static int code = 0;
  return code;
}
