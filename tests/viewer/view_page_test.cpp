#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <strata/viewer/patch_blocks.hpp>
#include <strata/viewer/view_page.hpp>
#include <string>

#include "test_support.hpp"
#include "viewer/fixtures.hpp"

namespace strata::viewer {
namespace {

std::vector<std::uint8_t> unbase64(const std::string& s) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : s) {
    if (c == '=') break;
    acc = (acc << 6) | static_cast<std::uint32_t>(kAlphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xff));
    }
  }
  return out;
}

std::vector<std::uint16_t> u16(const std::string& s) {
  const std::vector<std::uint8_t> b = unbase64(s);
  std::vector<std::uint16_t> out;
  for (std::size_t i = 0; i + 1 < b.size(); i += 2)
    out.push_back(static_cast<std::uint16_t>(b[i] | (b[i + 1] << 8)));
  return out;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// The JSON the page's script reads.
nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"strata-data\">";
  const std::size_t a = html.find(open) + open.size();
  return nlohmann::json::parse(html.substr(a, html.find("</script>", a) - a));
}

TEST(ViewPage, IsOneFileThatNeedsNoNetwork) {
  const mapping::MlsMap map = test::two_levels();
  ViewContent content;
  content.map = &map;
  content.title = "a </script><b>title";
  const std::string html = view_html(content);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(occurrences(html, "<script"), occurrences(html, "</script>"));
  EXPECT_EQ(occurrences(html, "<script src"), 0u);
  EXPECT_EQ(occurrences(html, "<link"), 0u);
  EXPECT_EQ(occurrences(html, "</script><b>"), 0u);             // the title cannot end a script
  EXPECT_NE(html.find("REVISION=\"111\""), std::string::npos);  // three.js r111 inlined
  EXPECT_NE(html.find("OrbitControls"), std::string::npos);
  EXPECT_EQ(page_data(html)["title"], "a </script><b>title");
}

TEST(ViewPage, CarriesEveryBoxWithItsHeightAndTraversability) {
  const mapping::MlsMap map = test::two_levels();
  const mapping::TraversabilityMap t = mapping::compute_traversability(map);
  ViewContent content;
  content.map = &map;
  content.traversability = &t;
  const nlohmann::json data = page_data(view_html(content));
  const std::vector<Block> blocks = make_blocks(map, {&t, {}});
  ASSERT_EQ(data["levels"].size(), 1u);  // no coarse level for a small map
  const nlohmann::json& level = data["levels"][0];
  ASSERT_EQ(level["count"].get<std::size_t>(), blocks.size());
  const std::vector<std::uint16_t> x = u16(level["x"]), top = u16(level["top"]);
  const std::vector<std::uint8_t> w = unbase64(level["w"]),
                                  trav = unbase64(level["traversability"]);
  const std::vector<std::uint8_t> height = unbase64(level["height"]);
  ASSERT_EQ(x.size(), blocks.size());
  const double z0 = data["z"][0], z1 = data["z"][1];
  const int origin_x = data["origin"][0];
  std::size_t cells = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    EXPECT_EQ(x[i] + origin_x, blocks[i].x0);
    EXPECT_EQ(w[i], blocks[i].w);
    EXPECT_NEAR(z0 + top[i] / 65535.0 * (z1 - z0), blocks[i].top, 1e-3);
    EXPECT_EQ(trav[i], std::lround(blocks[i].traversability * 250.0));
    EXPECT_EQ(height[i], blocks[i].top > 0.5f ? 255 : 0);  // the two ends of the height scale
    cells += blocks[i].patches;
  }
  EXPECT_EQ(cells, 80u * 40u);
  EXPECT_EQ(data["stats"]["patches"], 3200);
  EXPECT_TRUE(data["has"]["traversability"].get<bool>());
  EXPECT_FALSE(data["has"]["state"].get<bool>());
}

TEST(ViewPage, BigMapsGetACoarseLevelToo) {
  const mapping::MlsMap map = test::flat_map(
      200, 100, [](int x, int y) { return 0.03f * static_cast<float>((x * 7 + y * 3) % 11); });
  ViewContent content;
  content.map = &map;
  ViewParams params;
  params.coarse_above = 1000;
  params.coarse_budget = 500;
  const nlohmann::json data = page_data(view_html(content, params));
  ASSERT_EQ(data["levels"].size(), 2u);
  EXPECT_GT(data["levels"][0]["count"].get<std::size_t>(), 1000u);
  EXPECT_LE(data["levels"][1]["count"].get<std::size_t>(), 500u);
  EXPECT_EQ(data["levels"][1]["name"], "coarse");
}

TEST(ViewPage, CarriesTheRun) {
  const auto dir = strata::test::temp_dir("view") / "run";
  test::write_run(dir);
  const RunData run = read_run(dir.string());
  ViewContent content;
  content.map = &run.map;
  content.run = &run;
  content.state = [](mapping::PatchRef) { return mapping::ExplorationState::explored; };
  const nlohmann::json data = page_data(view_html(content));
  EXPECT_TRUE(data["has"]["state"].get<bool>());
  ASSERT_EQ(data["run"]["trajectory"].size(), 12u);  // x, y, z, yaw per scan
  EXPECT_DOUBLE_EQ(data["run"]["trajectory"][4].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(data["run"]["trajectory"][7].get<double>(), 0.5);  // yaw of scan 1
  EXPECT_EQ(data["run"]["decisions"].size(), 2u);
  EXPECT_EQ(data["run"]["decisions"][1]["scan"], 1);
  EXPECT_EQ(data["run"]["paths"][0]["points"].size(), 9u);
  const std::vector<std::uint8_t> state = unbase64(data["levels"][0]["state"]);
  for (std::uint8_t s : state) EXPECT_EQ(s & 3, 1);  // explored
}

TEST(ViewPage, AnEmptyMapGivesAPageWithoutBoxes) {
  const mapping::MlsMap empty;
  ViewContent content;
  content.map = &empty;
  const nlohmann::json data = page_data(view_html(content));
  EXPECT_TRUE(data["levels"].empty());  // the page says the map has no patches yet
  EXPECT_EQ(data["stats"]["patches"], 0);
}

TEST(ViewPage, RejectsBadInput) {
  EXPECT_THROW(view_html({}), std::invalid_argument);
  const mapping::MlsMap map = test::two_levels();
  ViewContent content;
  content.map = &map;
  ViewParams params;
  params.colouring = "rainbow";
  EXPECT_THROW(view_html(content, params), std::invalid_argument);
}

}  // namespace
}  // namespace strata::viewer
