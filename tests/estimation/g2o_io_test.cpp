#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/estimation/g2o_io.hpp>

#include "estimation/synthetic_graphs.hpp"
#include "test_support.hpp"

namespace strata::estimation {
namespace {

void expect_same_graph(const PoseGraph& a, const PoseGraph& b) {
  ASSERT_EQ(a.dimension, b.dimension);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].id, b.nodes[i].id);
    EXPECT_LT(
        (a.nodes[i].T_world_node.matrix() - b.nodes[i].T_world_node.matrix()).cwiseAbs().maxCoeff(),
        1e-12);
  }
  for (std::size_t k = 0; k < a.edges.size(); ++k) {
    EXPECT_EQ(a.edges[k].from, b.edges[k].from);
    EXPECT_EQ(a.edges[k].to, b.edges[k].to);
    EXPECT_EQ(a.edges[k].kind, b.edges[k].kind);
    EXPECT_LT((a.edges[k].T_from_to.matrix() - b.edges[k].T_from_to.matrix()).cwiseAbs().maxCoeff(),
              1e-12);
    EXPECT_EQ(a.edges[k].information, b.edges[k].information);
  }
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = (test::temp_dir("g2o") / name).string();
  data::write_file_atomically(path, text);
  return path;
}

// The reader's message, or "" if it did not throw ParseError.
std::string parse_error_of(const std::string& text) {
  const std::string path = write_text("bad.g2o", text);
  try {
    read_g2o(path);
  } catch (const data::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(G2oIo, RoundTrip3dAnd2d) {
  for (int dim : {2, 3}) {
    test::SyntheticGraph s = test::make_graph(dim, 30, 8, 0.1, 0.05);
    s.graph.edges[3].information(0, 1) = s.graph.edges[3].information(1, 0) =
        3.25;  // off-diagonal kept
    const std::string path = (test::temp_dir("g2o") / "graph.g2o").string();
    write_g2o(path, s.graph);
    expect_same_graph(s.graph, read_g2o(path));
  }
}

TEST(G2oIo, ReadsUpperTriangularInformationRowMajor) {
  const std::string path = write_text("one.g2o",
                                      "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n"
                                      "EDGE_SE2 0 1 1 0 0 11 12 13 22 23 33\n");
  const PoseGraph g = read_g2o(path);
  const Eigen::Matrix<double, 6, 6>& I = g.edges[0].information;
  EXPECT_EQ(I(0, 0), 11);
  EXPECT_EQ(I(0, 2), 13);
  EXPECT_EQ(I(2, 0), 13);
  EXPECT_EQ(I(1, 2), 23);
  EXPECT_EQ(I(2, 2), 33);
  EXPECT_EQ(I(3, 3), 0);
}

TEST(G2oIo, MalformedLinesFailNamingFileAndLine) {
  const std::string v = "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nVERTEX_SE3:QUAT 1 1 0 0 0 0 0 1\n";
  const std::string info = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n";
  EXPECT_NE(parse_error_of(v + "EDGE_SE3:QUAT 0 1 1 0 0 0 0 0 1 1 2\n").find("bad.g2o:3:"),
            std::string::npos);
  EXPECT_NE(parse_error_of(v + "EDGE_SE3:QUAT 0 1 1 0 zero 0 0 0 1" + info)
                .find("bad.g2o:3: not a number"),
            std::string::npos);
  EXPECT_NE(
      parse_error_of(v + "EDGE_SE3:QUAT 0 1 1 0 nan 0 0 0 1" + info).find("bad.g2o:3: non-finite"),
      std::string::npos);
  EXPECT_NE(parse_error_of(v + "EDGE_SE3:QUAT 0 7 1 0 0 0 0 0 1" + info)
                .find("bad.g2o:3: edge to missing vertex 7"),
            std::string::npos);
  EXPECT_NE(
      parse_error_of(v + "EDGE_SE3:QUAT 0 1 1 0 0 0 0 0 2" + info).find("bad.g2o:3: quaternion"),
      std::string::npos);
  EXPECT_NE(
      parse_error_of(v + "VERTEX_SE3:QUAT 1 0 0 0 0 0 0 1\n").find("bad.g2o:3: duplicate vertex 1"),
      std::string::npos);
  EXPECT_NE(parse_error_of(v + "VERTEX_XY 2 0 0\n").find("bad.g2o:3: unsupported record"),
            std::string::npos);
  EXPECT_NE(parse_error_of(v + "VERTEX_SE2 2 0 0 0\n").find("bad.g2o:3: 2D and 3D"),
            std::string::npos);
  EXPECT_NE(parse_error_of(
                v + "EDGE_SE3:QUAT 0 1 1 0 0 0 0 0 1 -1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n")
                .find("bad.g2o:3: information matrix is not positive definite"),
            std::string::npos);
  EXPECT_NE(parse_error_of("# empty\n").find("no vertices and no edges"), std::string::npos);
  // Issue 11: finite measurements of an edges-only file that compose to an infinite guess.
  EXPECT_NE(
      parse_error_of("EDGE_SE2 0 1 1e308 0 0 1 0 0 1 0 1\nEDGE_SE2 1 2 1e308 0 0 1 0 0 1 0 1\n")
          .find("bad.g2o: the edges compose to a non-finite pose of vertex 2"),
      std::string::npos);
}

// Graphs as published: each oddity loads with one warning naming the line and the treatment.
TEST(G2oIo, GraphsAsPublishedLoadWithOneWarningEach) {
  const std::string v =
      "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nVERTEX_SE3:QUAT 1 1 0 0 0 0 0 1\n"
      "VERTEX_SE3:QUAT 2 2 0 0 0 0 0 1\n";
  const std::string edge01 = "EDGE_SE3:QUAT 0 1 1 0 0 0 0 0 1";
  const std::string identity = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n";
  auto load = [&](const std::string& text, std::vector<std::string>& warnings) {
    warnings.clear();
    return read_g2o(write_text("pub.g2o", text), &warnings);
  };
  std::vector<std::string> w;
  // Not positive definite as a whole (a large cross term between x and qx), blocks are: the
  // block-diagonal part.
  const std::string cross = " 1 0 0 5 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n";
  PoseGraph g = load(v + edge01 + cross + "EDGE_SE3:QUAT 1 2 1 0 0 0 0 0 1" + identity, w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("pub.g2o:4: "), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("block-diagonal part is used"), std::string::npos) << w[0];
  EXPECT_EQ(g.edges[0].information(0, 3), 0.0);
  EXPECT_EQ(g.edges[0].information(0, 0), 1.0);
  EXPECT_TRUE(validate(g).empty());
  // Zero information: dropped.
  const std::string zero = " 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n";
  g = load(v + edge01 + identity + "EDGE_SE3:QUAT 1 2 1 0 0 0 0 0 1" + identity +
               "EDGE_SE3:QUAT 0 2 2 0 0 0 0 0 1" + zero,
           w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("pub.g2o:6: the information matrix is zero"), std::string::npos) << w[0];
  EXPECT_EQ(g.edges.size(), 2u);
  // Missing information: the identity.
  g = load(v + edge01 + "\nEDGE_SE3:QUAT 1 2 1 0 0 0 0 0 1" + identity, w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("pub.g2o:4: the edge has no information matrix"), std::string::npos) << w[0];
  EXPECT_TRUE(g.edges[0].information.isIdentity());
  // A self-loop: dropped. A duplicate edge: both kept.
  g = load(v + edge01 + identity + "EDGE_SE3:QUAT 1 1 0 0 0 0 0 0 1" + identity + edge01 +
               identity + "EDGE_SE3:QUAT 1 2 1 0 0 0 0 0 1" + identity,
           w);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("pub.g2o:5: the edge connects vertex 1 to itself"), std::string::npos)
      << w[0];
  EXPECT_NE(w[1].find("pub.g2o:6: the edge 0-1 repeats the one on line 4"), std::string::npos)
      << w[1];
  EXPECT_EQ(g.edges.size(), 3u);
  // A vertex without edges and two components.
  g = load(v + "VERTEX_SE3:QUAT 3 3 0 0 0 0 0 1\nVERTEX_SE3:QUAT 4 4 0 0 0 0 0 1\n" + edge01 +
               identity + "EDGE_SE3:QUAT 3 4 1 0 0 0 0 0 1" + identity,
           w);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("1 vertices have no edges (the first: id 2)"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("2 connected components"), std::string::npos) << w[1];
  // Blocks not positive definite either: rejected, naming the line.
  EXPECT_NE(
      parse_error_of(v + edge01 + " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 -1 0 0 1 0 1\n")
          .find("bad.g2o:4: information matrix is not positive definite, and neither are its"),
      std::string::npos);
  // 2D, the same rule on (x, y) and theta.
  g = load("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 1 0 3 1 0 1\n", w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("block-diagonal"), std::string::npos) << w[0];
}

TEST(G2oIo, EdgesOnlyFileGetsItsGuessFromASpanningTree) {
  // Exact measurements of a known trajectory: composing them along any spanning tree gives the
  // truth back, relative to node 0 at the origin.
  test::SyntheticGraph s = test::make_graph(3, 20, 6, 0.0, 0.0);
  const std::string full = (test::temp_dir("g2o") / "full.g2o").string();
  write_g2o(full, s.graph);
  std::istringstream in(data::read_file(full));
  std::string edges_only, line;
  while (std::getline(in, line)) {
    if (line.rfind("EDGE", 0) == 0) edges_only += line + "\n";
  }
  const PoseGraph g = read_g2o(write_text("edges.g2o", edges_only));
  ASSERT_EQ(g.nodes.size(), 20u);
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    test::expect_pose_near(g.nodes[i].T_world_node, s.truth[i], 1e-9, 1e-9);
  }
}

TEST(G2oIo, CorruptLineInARealGraphIsNamed) {
  const auto dir = test::shared_data("se_sync_pose_graphs");
  if (!dir) GTEST_SKIP() << test::missing_data_message("se_sync_pose_graphs");
  std::istringstream in(data::read_file(*dir + "/smallGrid3D.g2o"));
  std::string text, line;
  for (int n = 1; std::getline(in, line); ++n)
    text += (n == 200 ? line.substr(0, line.size() / 2) + " x" : line) + "\n";
  const std::string msg = parse_error_of(text);
  EXPECT_NE(msg.find("bad.g2o:200:"), std::string::npos) << msg;
}

TEST(G2oIo, ReadsEveryBenchmarkFile) {
  const auto dir = test::shared_data("se_sync_pose_graphs");
  if (!dir) GTEST_SKIP() << test::missing_data_message("se_sync_pose_graphs");
  const PoseGraph csail = read_g2o(*dir + "/CSAIL.g2o");  // edges only
  EXPECT_EQ(csail.dimension, 2);
  EXPECT_EQ(csail.nodes.size(), 1045u);
  EXPECT_EQ(csail.edges.size(), 1172u);
  const PoseGraph garage = read_g2o(*dir + "/parking-garage.g2o");
  EXPECT_EQ(garage.dimension, 3);
  EXPECT_EQ(garage.nodes.size(), 1661u);
  EXPECT_EQ(garage.edges.size(), 6275u);
  EXPECT_TRUE(validate(garage).empty());
}

}  // namespace
}  // namespace strata::estimation
