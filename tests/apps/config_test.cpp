// The YAML configuration (apps/config/): only the keys present override, unknown keys and bad
// values are one-line errors naming file, line and key, and the printed configuration loads back
// unchanged.

#include <gtest/gtest.h>

#include <fstream>

#include "config/stack_config.hpp"
#include "config/yaml_config.hpp"
#include "test_support.hpp"

namespace strata::apps::config {
namespace {

std::string error_of(const std::string& yaml, StackConfig& c, bool check = true) {
  try {
    apply_yaml(
        yaml, "cfg.yaml", [&](Visitor& v) { visit(v, c); }, check);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

std::string error_of(const std::string& yaml) {
  StackConfig c;
  return error_of(yaml, c);
}

void apply(const std::string& yaml, StackConfig& c, bool check = true) {
  apply_yaml(
      yaml, "cfg.yaml", [&](Visitor& v) { visit(v, c); }, check);
}

TEST(Config, OnlyTheKeysPresentOverride) {
  StackConfig c;
  c.pipeline.loops.max_candidates = 7;  // set by the caller before loading: kept
  apply(
      "pipeline:\n"
      "  loops:\n"
      "    search_radius: 6.5\n"
      "  registration:\n"
      "    coarse:\n"
      "      method: gicp\n"
      "  use_mcl: false\n"
      "  mcl:\n"
      "    seed: 18446744073709551615\n"
      "planner:\n"
      "  type: rrtstar\n"
      "  footprint: {width: 0.6}\n"
      "sim:\n"
      "  ground_truth:\n"
      "    variance: 2.5e-4\n",
      c);
  const StackConfig d;
  EXPECT_EQ(c.pipeline.loops.search_radius, 6.5);
  EXPECT_EQ(c.pipeline.loops.max_candidates, 7);
  EXPECT_EQ(c.pipeline.loops.min_separation, d.pipeline.loops.min_separation);
  EXPECT_EQ(c.pipeline.registration.coarse.method, estimation::CoarseMethod::gicp);
  EXPECT_EQ(c.pipeline.registration.coarse.voxel_size, d.pipeline.registration.coarse.voxel_size);
  // The pipeline's own registration defaults (not RegistrationParams') stay where not named.
  EXPECT_EQ(c.pipeline.registration.refine.translation_tolerance,
            d.pipeline.registration.refine.translation_tolerance);
  EXPECT_FALSE(c.pipeline.use_mcl);
  EXPECT_EQ(c.pipeline.mcl.seed, 18446744073709551615ull);
  EXPECT_EQ(c.pipeline.mcl.kidnap_ratio, d.pipeline.mcl.kidnap_ratio);
  EXPECT_EQ(c.planner.type, planning::PlannerType::rrtstar);
  EXPECT_EQ(c.planner.footprint.width, 0.6);
  EXPECT_EQ(c.planner.footprint.length, d.planner.footprint.length);
  EXPECT_EQ(c.sim.ground_truth.variance, 2.5e-4f);
  EXPECT_EQ(c.sim.robot.speed, d.sim.robot.speed);
  // A list replaces the default list whole.
  apply("exploration:\n  candidates:\n    unseen_elevations: [-0.2, -0.5]\n", c);
  EXPECT_EQ(c.exploration.candidates.unseen_elevations, (std::vector<double>{-0.2, -0.5}));
  EXPECT_EQ(c.exploration.candidates.beam_elevations, d.exploration.candidates.beam_elevations);
}

TEST(Config, EmptyFileAndEmptySectionsChangeNothing) {
  StackConfig c;
  apply("", c);
  apply("# nothing\n", c);
  apply("pipeline:\n  loops:\n", c);
  EXPECT_EQ(print_config(c), print_config(StackConfig{}));
}

TEST(Config, UnknownKeyNamesPathFileAndLine) {
  const std::string e =
      error_of("pipeline:\n  loops:\n    search_radius: 3\n    serch_radius: 3\n");
  EXPECT_EQ(
      e.rfind("cfg.yaml:4: unknown key 'pipeline.loops.serch_radius' (pipeline.loops has: enabled, "
              "search_radius",
              0),
      0u)
      << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_EQ(error_of("pipelin:\n  x: 1\n")
                .rfind("cfg.yaml:1: unknown key 'pipelin' (the top level has: "
                       "pipeline, planner, exploration, loop, sim)",
                       0),
            0u);
  EXPECT_NE(error_of("planner:\n  footprint:\n    depth: 1\n").find("'planner.footprint.depth'"),
            std::string::npos);
  // A robot scans with its laser's beams, field of view and range: the pattern has no keys
  // for them that it would read and then not use.
  EXPECT_NE(error_of("exploration:\n  scan_pattern:\n    beams: 91\n")
                .find("unknown key 'exploration.scan_pattern.beams'"),
            std::string::npos);
  EXPECT_NE(error_of("sim:\n  drive:\n    pattern:\n      max_range: 10\n")
                .find("unknown key 'sim.drive.pattern.max_range'"),
            std::string::npos);
}

TEST(Config, ApplyReportsTheKeysGivenWhateverTheirValues) {
  StackConfig c;
  KeySet given;
  apply_yaml(
      "pipeline:\n  traversability:\n    max_step: 0.1\nloop: {max_scans: 200}\n", "cfg.yaml",
      [&](Visitor& v) { visit(v, c); }, true, &given);
  EXPECT_EQ(given, (KeySet{"pipeline", "pipeline.traversability",
                           "pipeline.traversability.max_step", "loop", "loop.max_scans"}));
}

// yaml-cpp finds the first of two equal keys: the second value was dropped without a word.
TEST(Config, AKeyGivenTwiceIsAnError) {
  EXPECT_EQ(error_of("planner:\n  time_limit: 1\n  time_limit: 2\n"),
            "cfg.yaml:3: key 'time_limit' given twice in its section (first on line 2)");
  EXPECT_EQ(
      error_of("planner:\n  time_limit: 1\nloop:\n  max_scans: 3\nplanner:\n  type: rrtstar\n"),
      "cfg.yaml:5: key 'planner' given twice in its section (first on line 1)");
  // The same name in different sections is no repeat.
  EXPECT_EQ(error_of("pipeline:\n  traversability:\n    max_step: 0.1\nplanner:\n"
                     "  traversability:\n    max_step: 0.1\n"),
            "");
}

TEST(Config, WrongTypesNameTheKey) {
  EXPECT_EQ(error_of("pipeline:\n  loops:\n    search_radius: far\n"),
            "cfg.yaml:3: pipeline.loops.search_radius: expected a number, got 'far'");
  EXPECT_EQ(error_of("pipeline:\n  loops:\n    min_separation: 2.5\n"),
            "cfg.yaml:3: pipeline.loops.min_separation: expected an integer, got '2.5'");
  EXPECT_EQ(error_of("pipeline:\n  use_mcl: maybe\n"),
            "cfg.yaml:2: pipeline.use_mcl: expected true or false, got 'maybe'");
  EXPECT_EQ(error_of("pipeline:\n  mcl:\n    seed: -3\n"),
            "cfg.yaml:3: pipeline.mcl.seed: expected a non-negative integer, got '-3'");
  EXPECT_EQ(error_of("pipeline:\n  registration:\n    coarse:\n      method: ndt\n"),
            "cfg.yaml:4: pipeline.registration.coarse.method: expected one of none, icp, gicp, got "
            "'ndt'");
  EXPECT_EQ(error_of("pipeline:\n  loops: 3\n"),
            "cfg.yaml:2: pipeline.loops: expected a map of keys, got '3'");
  EXPECT_EQ(error_of("pipeline:\n  map:\n    resolution: [1, 2]\n"),
            "cfg.yaml:3: pipeline.map.resolution: expected a number, got a list");
  EXPECT_EQ(error_of("exploration:\n  candidates:\n    unseen_elevations: -0.1\n"),
            "cfg.yaml:3: exploration.candidates.unseen_elevations: expected a list of numbers, "
            "got '-0.1'");
  EXPECT_EQ(error_of("exploration:\n  candidates:\n    beam_elevations: [0.1, low]\n"),
            "cfg.yaml:3: exploration.candidates.beam_elevations: expected a list of numbers, got "
            "a list");
  EXPECT_EQ(error_of("- 1\n- 2\n"), "cfg.yaml:1: a configuration is a map of keys, got a list");
  EXPECT_EQ(error_of("pipeline: [\n").rfind("cfg.yaml:", 0), 0u);
}

TEST(Config, ValuesValidateRejectsNameKeyFileAndLine) {
  // Checked by the nested struct's own validate() (MlsParams) ...
  const std::string a = error_of("pipeline:\n  map:\n    gap: 0.3\n    resolution: -1\n");
  EXPECT_EQ(a.rfind("cfg.yaml:4: invalid pipeline.map: ", 0), 0u) << a;
  EXPECT_NE(a.find("resolution"), std::string::npos) << a;
  // ... and by the pipeline's (loops.* is checked there).
  const std::string b = error_of("pipeline:\n  use_mcl: true\n  loops:\n    search_radius: 0\n");
  EXPECT_EQ(b, "cfg.yaml:4: invalid pipeline: loops.search_radius must be > 0 m") << b;
  EXPECT_NE(error_of("planner:\n  time_limit: -2\n").find("cfg.yaml:2: invalid planner: "),
            std::string::npos);
  EXPECT_NE(error_of("sim:\n  robot:\n    speed: 0\n").find("cfg.yaml:3: invalid sim.robot: "),
            std::string::npos);
  const std::string c =
      error_of("exploration:\n  candidates:\n    samples: 5\n    unseen_elevations: []\n");
  EXPECT_EQ(c, "cfg.yaml:4: invalid exploration.candidates: unseen_elevations must not be empty")
      << c;
}

TEST(Config, DefaultsPrintAndLoadBackUnchanged) {
  const std::string text = print_config(StackConfig{});
  EXPECT_NE(text.find("\n    search_radius: 4\n"), std::string::npos) << text;
  EXPECT_NE(text.find("      method: none\n"), std::string::npos);  // the pipeline's own default
  EXPECT_NE(text.find("  resolution: 0.1\n"), std::string::npos);
  EXPECT_NE(text.find("  scratch_dir: \"\"\n"), std::string::npos);
  StackConfig back;
  back.pipeline.loops.search_radius = 99;  // overwritten: the printed text names every key
  apply(text, back);
  EXPECT_EQ(print_config(back), text);
  EXPECT_EQ(back.pipeline.loops.search_radius, 4.0);
  EXPECT_EQ(back.pipeline.acceptance.max_rotation,
            estimation::AcceptanceParams{}.max_rotation);  // bit for bit
}

// Gives every visited field a value different from its default (numbers nudged by awkward
// fractions, flags flipped, the next enum name, strings with quotes), so that a round trip shows
// each key is printed and loaded into the field it came from.
class Perturb final : public Visitor {
 public:
  void value(const char*, double& v) override { v = v * 1.37 + 0.1 / 3.0 + n_++ * 1e-3; }
  void value(const char*, float& v) override { v = v * 1.37f + 0.1f / 3.0f; }
  void value(const char*, int& v) override { v += 3 + n_++; }
  void value(const char*, std::uint32_t& v) override { v += 4000000000u; }
  void value(const char*, std::uint64_t& v) override { v = ~v - 5; }
  void value(const char*, bool& v) override { v = !v; }
  void value(const char*, std::string& v) override { v += "a \"quoted\": yes\\no"; }
  void value(const char*, std::vector<double>& v) override {
    for (double& x : v) x = x * 1.37 + 0.1 / 3.0;
    v.push_back(-0.1 / 7.0);
  }

 protected:
  void choice(const char*, std::string& v, const std::vector<std::string>& names) override {
    const auto it = std::find(names.begin(), names.end(), v);
    v = names[(static_cast<std::size_t>(it - names.begin()) + 1) % names.size()];
  }
  void begin_section(const char*) override {}
  void end_section(const std::string&) override {}

 private:
  int n_ = 0;
};

TEST(Config, EveryFieldPrintsAndLoadsIntoItself) {
  StackConfig changed;
  Perturb perturb;
  visit(perturb, changed);
  const std::string text = print_config(changed);
  ASSERT_NE(text, print_config(StackConfig{}));
  StackConfig back;
  apply(text, back, /*check=*/false);  // nudged values need not be valid, only the same
  EXPECT_EQ(print_config(back), text);
  EXPECT_EQ(back.pipeline.scratch_dir, changed.pipeline.scratch_dir);
  EXPECT_EQ(back.pipeline.mcl.seed, changed.pipeline.mcl.seed);
  EXPECT_EQ(back.planner.seed, changed.planner.seed);
  EXPECT_EQ(back.pipeline.preprocess.approximate, changed.pipeline.preprocess.approximate);
}

TEST(Config, LoadConfigNamesAFileItCannotRead) {
  StackConfig c;
  const auto dir = test::temp_dir("config");
  try {
    load_config((dir / "none.yaml").string(), c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "none.yaml").string() + ": cannot read the configuration file");
  }
  std::ofstream((dir / "c.yaml").string()) << "pipeline:\n  base_height: 0.25\n";
  load_config((dir / "c.yaml").string(), c);
  EXPECT_EQ(c.pipeline.base_height, 0.25);
}

}  // namespace
}  // namespace strata::apps::config
