// The estimation layers derived from the MLS map (registration's wall lines, MCL's candidate
// patches) kept current from map deltas equal a full recomputation after every real scan.

#include <gtest/gtest.h>

#include <strata/data/threedtk_reader.hpp>
#include <strata/estimation/mapping_pipeline.hpp>
#include <strata/estimation/mcl.hpp>
#include <strata/estimation/registration_map_layer.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/traversability.hpp>

#include "test_support.hpp"

namespace strata::estimation {
namespace {

struct ThreeDtk {
  std::vector<data::Scan> scans;
  mapping::InsertParams insert;
};

std::optional<ThreeDtk> three_dtk() {
  const auto dir = strata::test::shared_data("3dtk_dat_three_scans");
  if (!dir) return std::nullopt;
  ThreeDtk t;
  t.insert.min_range = data::kThreeDtkMinRange;
  t.insert.max_range = data::kThreeDtkMaxRange;
  for (int i : data::list_3dtk_scans(*dir)) t.scans.push_back(data::read_3dtk_scan(*dir, i));
  return t;
}

TEST(DerivedLayers, RegistrationWallsFromDeltasEqualRecomputation) {
  const auto data = three_dtk();
  if (!data) GTEST_SKIP() << strata::test::missing_data_message("3dtk_dat_three_scans");
  mapping::MlsMap map;
  RegistrationMapLayer layer;
  for (const data::Scan& s : data->scans) {
    const mapping::InsertStats st = mapping::insert_scan(map, s, data->insert);
    layer.update(map, st.delta);
    EXPECT_EQ(layer.revision(), map.revision());
    EXPECT_TRUE(layer == RegistrationMapLayer(map));
  }
  EXPECT_GT(layer.wall_count(), 500u);
}

TEST(DerivedLayers, MclCandidatesFromDeltasEqualRecomputation) {
  const auto data = three_dtk();
  if (!data) GTEST_SKIP() << strata::test::missing_data_message("3dtk_dat_three_scans");
  mapping::MlsMap map;
  mapping::insert_scan(map, data->scans[0], data->insert);
  mapping::TraversabilityMap trav = mapping::compute_traversability(map);
  MonteCarloLocalization mcl(map, &trav);
  for (std::size_t k = 1; k < data->scans.size(); ++k) {
    const mapping::InsertStats st = mapping::insert_scan(map, data->scans[k], data->insert);
    mapping::update_traversability(trav, map, st.delta);
    mcl.update(map, st.delta);
    EXPECT_EQ(mcl.revision(), map.revision());
    const MonteCarloLocalization fresh(map, &trav);
    EXPECT_EQ(mcl.candidates(), fresh.candidates()) << "after scan " << k;
  }
  EXPECT_GT(mcl.candidates().size(), 1000u);
  // A delta that skips a change makes it recompute.
  mapping::MlsMap other = map;
  mapping::insert_scan(other, data->scans[0], data->insert);
  const mapping::InsertStats st = mapping::insert_scan(map, data->scans[0], data->insert);
  const mapping::InsertStats again = mapping::insert_scan(map, data->scans[1], data->insert);
  mapping::update_traversability(trav, map, again.delta);
  mcl.update(map, again.delta);  // st.delta was never applied
  EXPECT_EQ(mcl.candidates(), MonteCarloLocalization(map, &trav).candidates());
  EXPECT_THROW(mcl.update(other, st.delta), std::invalid_argument);
}

// A layer that records the revisions it was handed.
struct Revisions final : mapping::MapLayer {
  std::uint64_t rev = 0;
  std::vector<std::uint64_t> seen;
  void update(const mapping::MlsMap& map, const mapping::MapDelta&) override {
    rev = map.revision();
    seen.push_back(rev);
  }
  std::uint64_t revision() const override { return rev; }
};

// The pipeline's own layers, brought up to date when read (nothing attached) or after every
// scan (a layer attached), equal a recomputation on its map either way.
TEST(DerivedLayers, PipelineLayersEqualRecomputationWhenRead) {
  const auto data = three_dtk();
  if (!data) GTEST_SKIP() << strata::test::missing_data_message("3dtk_dat_three_scans");
  for (const bool attach : {false, true}) {
    MappingPipelineParams p;
    p.insert = data->insert;
    p.preprocess.min_range = data->insert.min_range;
    p.preprocess.max_range = data->insert.max_range;
    MappingPipeline pipeline(p);
    Revisions other;
    if (attach) pipeline.attach(other);
    for (const data::Scan& s : data->scans) {
      ScanInput in;
      in.points_sensor = s.points;
      in.T_odom_base = s.T_world_sensor;
      pipeline.add_scan(in);
      if (attach) {
        EXPECT_EQ(other.revision(), pipeline.map().revision());
        EXPECT_TRUE(pipeline.traversability() ==
                    mapping::compute_traversability(pipeline.map(), p.traversability));
      }
    }
    pipeline.finish();
    const mapping::TraversabilityMap fresh =
        mapping::compute_traversability(pipeline.map(), p.traversability);
    EXPECT_TRUE(pipeline.traversability() == fresh) << "attached: " << attach;
    EXPECT_EQ(pipeline.traversability().revision, pipeline.map().revision());
    ASSERT_NE(pipeline.mcl(), nullptr);
    EXPECT_EQ(pipeline.mcl()->revision(), pipeline.map().revision());
    EXPECT_EQ(
        pipeline.mcl()->candidates(),
        MonteCarloLocalization(pipeline.map(), &pipeline.traversability(), p.mcl).candidates());
  }
}

}  // namespace
}  // namespace strata::estimation
