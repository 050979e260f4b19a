#include <gtest/gtest.h>

#include <strata/exploration/utility.hpp>

namespace strata::exploration {
namespace {

std::vector<Evaluation> three() {
  // gains 10, 20, 5 nat; costs 4, 10, 2: normalised by max gain 20 and max cost 10.
  return {{0, 10.0, 4.0, 0.0}, {1, 20.0, 10.0, 0.0}, {2, 5.0, 2.0, 0.0}};
}

TEST(Utility, PaperEquationFourByHand) {
  std::vector<Evaluation> e = three();
  const auto best = score(e, 0.5);
  EXPECT_NEAR(e[0].utility, 0.5 * 0.5 + 0.5 * 0.6, 1e-12);
  EXPECT_NEAR(e[1].utility, 0.5 * 1.0 + 0.5 * 0.0, 1e-12);
  EXPECT_NEAR(e[2].utility, 0.5 * 0.25 + 0.5 * 0.8, 1e-12);
  EXPECT_EQ(best, 0u);
  // The default alpha 0.55: 0.545, 0.55, 0.4975.
  e = three();
  EXPECT_EQ(score(e, UtilityParams{}.alpha), 1u);
  EXPECT_NEAR(e[0].utility, 0.545, 1e-12);
}

TEST(Utility, AlphaZeroTakesTheCheapestAndAlphaOneTheMostInformative) {
  std::vector<Evaluation> e = three();
  EXPECT_EQ(score(e, 0.0), 2u);
  EXPECT_EQ(score(e, 1.0), 1u);
  UtilityParams p;
  p.strategy = Strategy::nearest_frontier;
  EXPECT_EQ(strategy_alpha(p), 0.0);
  p.strategy = Strategy::max_gain;
  EXPECT_EQ(strategy_alpha(p), 1.0);
  p.strategy = Strategy::paper;
  EXPECT_EQ(strategy_alpha(p), 0.55);
}

TEST(Utility, TiesGoToTheCheaperAndZeroMaximaContributeNothing) {
  // Equal gains, no cost spread: with alpha 1 every utility is 1; the cheaper one wins.
  std::vector<Evaluation> e = {{0, 3.0, 5.0, 0.0}, {1, 3.0, 4.0, 0.0}, {2, 3.0, 6.0, 0.0}};
  EXPECT_EQ(score(e, 1.0), 1u);
  // No gain anywhere: only the cost term counts.
  e = {{0, 0.0, 5.0, 0.0}, {1, 0.0, 1.0, 0.0}};
  EXPECT_EQ(score(e, 0.9), 1u);
  EXPECT_NEAR(e[1].utility, 0.1 * 0.8, 1e-12);
  // A single candidate at the robot (cost 0): utility alpha * 1.
  e = {{0, 2.0, 0.0, 0.0}};
  EXPECT_EQ(score(e, 0.55), 0u);
  EXPECT_NEAR(e[0].utility, 0.55, 1e-12);
  e.clear();
  EXPECT_FALSE(score(e, 0.55).has_value());
}

TEST(Utility, StrategyNamesAndBadInput) {
  for (const Strategy s : {Strategy::paper, Strategy::nearest_frontier, Strategy::max_gain}) {
    EXPECT_EQ(parse_strategy(to_string(s)), s);
  }
  EXPECT_FALSE(parse_strategy("random").has_value());
  std::vector<Evaluation> e = three();
  EXPECT_THROW(score(e, 1.5), std::invalid_argument);
  e[0].gain = -1.0;
  EXPECT_THROW(score(e, 0.5), std::invalid_argument);
  UtilityParams p;
  p.alpha = -0.1;
  EXPECT_NE(validate(p).find("alpha"), std::string::npos);
}

}  // namespace
}  // namespace strata::exploration
