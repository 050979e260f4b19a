// Issue 5's estimation benchmark in one run: pose-graph solve time to the published optimum
// (sphere2500, torus3D), one MCL update (1,000 particles, 500 beams), and registration per pair
// against PCL's GICP. Each part prints its table; one JSON holds all three.
// Usage: estimation_bench [--data DIR] [--repeat N] [--json FILE]

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <strata/data/atomic_file.hpp>
#include <string>
#include <vector>

int run_pose_graph_bench(int argc, char** argv);
int run_mcl_bench(int argc, char** argv);
int run_registration_bench(int argc, char** argv);

namespace {

int call(int (*part)(int, char**), std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return part(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

int main(int argc, char** argv) {
  std::string data_dir = std::getenv("STRATA_DATA_DIR") ? std::getenv("STRATA_DATA_DIR") : "";
  std::string json_path = "estimation_bench.json", repeat = "3";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) {
      data_dir = argv[++i];
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = argv[++i];
    } else if (a == "--json" && i + 1 < argc) {
      json_path = argv[++i];
    } else {
      std::cerr << "estimation_bench: unknown argument '" << a
                << "' (usage: estimation_bench [--data DIR] [--repeat N] [--json FILE])\n";
      return 2;
    }
  }
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / "strata_estimation_bench";
  std::filesystem::create_directories(tmp);
  auto with_data = [&](std::vector<std::string> args) {
    if (!data_dir.empty()) {
      args.push_back("--data");
      args.push_back(data_dir);
    }
    return args;
  };
  const std::string pg = (tmp / "pose_graph.json").string(), mcl = (tmp / "mcl.json").string(),
                    reg = (tmp / "registration.json").string();
  std::printf("== pose graphs\n");
  const int a =
      call(run_pose_graph_bench, with_data({"pose_graph_bench", "--repeat", repeat, "--json", pg}));
  std::printf("\n== Monte Carlo localization\n");
  const int b = call(run_mcl_bench, {"mcl_bench", "--repeat", "20", "--json", mcl});
  std::printf("\n== registration\n");
  const int c = call(run_registration_bench,
                     with_data({"registration_bench", "--repeat", repeat, "--json", reg}));
  nlohmann::json all;
  for (const auto& [name, file, rc] :
       {std::tuple{"pose_graph", pg, a}, {"mcl", mcl, b}, {"registration", reg, c}}) {
    if (rc == 0 && std::filesystem::exists(file))
      all[name] = nlohmann::json::parse(strata::data::read_file(file));
  }
  strata::data::write_file_atomically(json_path, all.dump(2) + "\n");
  std::printf("\nwrote %s\n", json_path.c_str());
  return a || b || c ? 1 : 0;
}
