#include <Eigen/Cholesky>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/estimation/g2o_io.hpp>
#include <strata/estimation/graph_components.hpp>
#include <string_view>
#include <system_error>
#include <vector>

namespace strata::estimation {
namespace {

using data::ParseError;

// Collects one-line warnings "file:line: treatment" (nothing when the caller passed no list).
struct Warnings {
  std::vector<std::string>* out = nullptr;
  void operator()(const std::string& file, std::size_t line, const std::string& what) const {
    if (out) out->push_back(file + ":" + std::to_string(line) + ": " + what);
  }
  void operator()(const std::string& file, const std::string& what) const {
    if (out) out->push_back(file + ": " + what);
  }
};

struct RawEdge {
  int from_id = 0;
  int to_id = 0;
  std::size_t line = 0;
  PoseGraphEdge edge;
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) tokens.push_back(line.substr(i, j - i));
    i = j;
  }
  return tokens;
}

class LineParser {
 public:
  LineParser(const std::string& file, std::size_t line) : file_(file), line_(line) {}

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  [[noreturn]] void fail(const std::string& reason) const {
    throw ParseError::at_line(file_, line_, reason);
  }
  double number(std::string_view token) const {
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (first != last && *first == '+') ++first;  // from_chars rejects a leading '+'
    double v = 0.0;
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || end != last) fail("not a number: '" + std::string(token) + "'");
    if (!std::isfinite(v)) fail("non-finite value: '" + std::string(token) + "'");
    return v;
  }
  int id(std::string_view token) const {
    int v = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || end != token.data() + token.size()) {
      fail("not an integer id: '" + std::string(token) + "'");
    }
    return v;
  }
  std::vector<double> numbers(const std::vector<std::string_view>& t, std::size_t first) const {
    std::vector<double> v;
    for (std::size_t i = first; i < t.size(); ++i) v.push_back(number(t[i]));
    return v;
  }
  Eigen::Quaterniond quaternion(double x, double y, double z, double w) const {
    Eigen::Quaterniond q(w, x, y, z);
    if (std::abs(q.norm() - 1.0) > 1e-3) fail("quaternion is not unit length");
    q.normalize();
    return q;
  }

 private:
  const std::string& file_;
  std::size_t line_;
};

void expect_count(const LineParser& p, const std::vector<std::string_view>& t, std::size_t n) {
  if (t.size() != n + 1) {
    p.fail(std::string(t[0]) + " needs " + std::to_string(n) + " values, got " +
           std::to_string(t.size() - 1));
  }
}

// The information matrix from its upper-triangular entries, row-major, as g2o writes it.
Eigen::Matrix<double, 6, 6> upper_triangular(const std::vector<double>& v, std::size_t first,
                                             int n) {
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  std::size_t k = first;
  for (int r = 0; r < n; ++r) {
    for (int c = r; c < n; ++c) m(r, c) = m(c, r) = v[k++];
  }
  return m;
}

// The treatment of an information matrix as published (DESIGN.md 7; README "Pose graphs as
// published"): positive definite as it is; else its block-diagonal part when the translation and
// rotation blocks are (what the chordal model uses anyway, as SE-Sync does); all zeros: the edge
// says nothing and is dropped (nullopt); otherwise an error.
bool is_pd(const Eigen::MatrixXd& m) {
  return Eigen::LLT<Eigen::MatrixXd>(m).info() == Eigen::Success && m.isApprox(m.transpose(), 1e-9);
}

std::optional<Eigen::Matrix<double, 6, 6>> repaired_information(
    const Eigen::Matrix<double, 6, 6>& info, int dim, const LineParser& p, Warnings& warn) {
  const int n = dim == 3 ? 6 : 3, nt = dim == 3 ? 3 : 2;
  if (is_pd(info.topLeftCorner(n, n))) return info;
  if (info.topLeftCorner(n, n).isZero(0.0)) {
    warn(p.file(), p.line(),
         "the information matrix is zero: the edge constrains nothing and is dropped");
    return std::nullopt;
  }
  if (is_pd(info.topLeftCorner(nt, nt)) && is_pd(info.block(nt, nt, n - nt, n - nt))) {
    Eigen::Matrix<double, 6, 6> b = Eigen::Matrix<double, 6, 6>::Zero();
    b.topLeftCorner(nt, nt) = info.topLeftCorner(nt, nt);
    b.block(nt, nt, n - nt, n - nt) = info.block(nt, nt, n - nt, n - nt);
    warn(
        p.file(), p.line(),
        "the information matrix is not positive definite, its translation and rotation blocks are: "
        "its block-diagonal part is used");
    return b;
  }
  p.fail(
      "information matrix is not positive definite, and neither are its translation and rotation "
      "blocks");
}

void parse_line(const std::vector<std::string_view>& t, const LineParser& p, int& dimension,
                std::map<int, Eigen::Isometry3d>& vertices, std::vector<RawEdge>& edges,
                std::size_t line_no, Warnings& warn) {
  const std::string_view tag = t[0];
  const int dim = (tag == "VERTEX_SE3:QUAT" || tag == "EDGE_SE3:QUAT") ? 3
                  : (tag == "VERTEX_SE2" || tag == "EDGE_SE2")         ? 2
                                                                       : 0;
  if (dim == 0) p.fail("unsupported record '" + std::string(tag) + "'");
  if (dimension != 0 && dimension != dim) p.fail("2D and 3D records mixed in one file");
  dimension = dim;
  if (tag == "VERTEX_SE3:QUAT" || tag == "VERTEX_SE2") {
    expect_count(p, t, dim == 3 ? 8 : 4);
    const int id = p.id(t[1]);
    const std::vector<double> v = p.numbers(t, 2);
    Eigen::Isometry3d T = planar_pose(v[0], v[1], dim == 2 ? v[2] : 0.0);
    if (dim == 3) {
      T.linear() = p.quaternion(v[3], v[4], v[5], v[6]).toRotationMatrix();
      T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    if (!vertices.emplace(id, T).second) p.fail("duplicate vertex " + std::to_string(id));
    return;
  }
  // An edge without its information block (7 or 3 values) gets g2o's default, the identity.
  const std::size_t with = dim == 3 ? 30 : 11, without = dim == 3 ? 9 : 5;
  if (t.size() != without + 1) expect_count(p, t, with);
  RawEdge raw;
  raw.line = line_no;
  raw.from_id = p.id(t[1]);
  raw.to_id = p.id(t[2]);
  const std::vector<double> v = p.numbers(t, 3);
  if (dim == 3) {
    raw.edge.T_from_to.linear() = p.quaternion(v[3], v[4], v[5], v[6]).toRotationMatrix();
    raw.edge.T_from_to.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  } else {
    raw.edge.T_from_to = planar_pose(v[0], v[1], v[2]);
  }
  if (raw.from_id == raw.to_id) {
    warn(p.file(), p.line(),
         "the edge connects vertex " + std::to_string(raw.from_id) +
             " to itself: it constrains nothing and is dropped");
    return;
  }
  if (t.size() == without + 1) {
    warn(p.file(), p.line(),
         "the edge has no information matrix: the identity is used (g2o's default)");
    raw.edge.information.setIdentity();
    if (dim == 2) raw.edge.information.bottomRightCorner<3, 3>().setZero();
  } else {
    const auto info =
        repaired_information(upper_triangular(v, dim == 3 ? 7 : 3, dim == 3 ? 6 : 3), dim, p, warn);
    if (!info) return;
    raw.edge.information = *info;
  }
  raw.edge.kind = std::abs(static_cast<long>(raw.to_id) - raw.from_id) == 1
                      ? EdgeKind::odometry
                      : EdgeKind::loop_closure;
  edges.push_back(raw);
}

// Warnings about the graph as a whole: edges measured twice, vertices nothing constrains, and
// components that share no edge (each keeps its first vertex fixed).
void note_structure(const std::string& path, const std::vector<RawEdge>& edges,
                    const PoseGraph& graph, const Warnings& warn) {
  std::map<std::pair<int, int>, std::size_t> first_line;
  for (const RawEdge& e : edges) {
    const auto key = std::minmax(e.from_id, e.to_id);
    const auto [it, fresh] = first_line.emplace(key, e.line);
    if (!fresh) {
      warn(path, e.line,
           "the edge " + std::to_string(e.from_id) + "-" + std::to_string(e.to_id) +
               " repeats the one on line " + std::to_string(it->second) +
               ": both are kept as independent measurements");
    }
  }
  std::vector<bool> linked(graph.nodes.size(), false);
  for (const PoseGraphEdge& e : graph.edges) linked[e.from] = linked[e.to] = true;
  const auto lone = static_cast<std::size_t>(std::count(linked.begin(), linked.end(), false));
  if (lone > 0 && !graph.nodes.empty()) {
    const auto first =
        static_cast<std::size_t>(std::find(linked.begin(), linked.end(), false) - linked.begin());
    warn(path, std::to_string(lone) + " vertices have no edges (the first: id " +
                   std::to_string(graph.nodes[first].id) + "): they keep their poses");
  }
  const GraphComponents c = connected_components(graph);
  if (c.count() > 1 + lone) {
    warn(path, "the graph has " + std::to_string(c.count() - lone) +
                   " connected components with edges: each keeps its first vertex fixed");
  }
}

}  // namespace

PoseGraph read_g2o(const std::string& path, std::vector<std::string>* warnings) {
  Warnings warn{warnings};
  const std::string text = data::read_file(path);
  int dimension = 0;
  std::map<int, Eigen::Isometry3d> vertices;
  std::vector<RawEdge> edges;
  std::size_t line_no = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++line_no;
    const std::vector<std::string_view> tokens =
        split(std::string_view(text).substr(start, end - start));
    start = end + 1;
    if (tokens.empty() || tokens[0].front() == '#') continue;
    parse_line(tokens, LineParser(path, line_no), dimension, vertices, edges, line_no, warn);
  }
  if (edges.empty() && vertices.empty())
    throw ParseError::in_file(path, "no vertices and no edges");
  if (dimension == 0) throw ParseError::in_file(path, "no usable vertices or edges");

  PoseGraph graph;
  graph.dimension = dimension;
  const bool has_vertices = !vertices.empty();
  if (!has_vertices) {  // nodes from the edges' ids; poses from a spanning tree below
    for (const RawEdge& e : edges) {
      vertices.emplace(e.from_id, Eigen::Isometry3d::Identity());
      vertices.emplace(e.to_id, Eigen::Isometry3d::Identity());
    }
  }
  std::map<int, std::size_t> index_of;
  for (const auto& [id, T] : vertices) {
    index_of[id] = graph.nodes.size();
    graph.nodes.push_back({id, T});
  }
  for (RawEdge& e : edges) {
    const auto a = index_of.find(e.from_id);
    const auto b = index_of.find(e.to_id);
    if (a == index_of.end() || b == index_of.end()) {
      const int missing = a == index_of.end() ? e.from_id : e.to_id;
      throw ParseError::at_line(path, e.line, "edge to missing vertex " + std::to_string(missing));
    }
    e.edge.from = a->second;
    e.edge.to = b->second;
    graph.edges.push_back(e.edge);
  }
  note_structure(path, edges, graph, warn);
  if (!has_vertices) {
    const std::vector<Eigen::Isometry3d> guess = spanning_tree_guess(graph);
    for (std::size_t i = 0; i < guess.size(); ++i) {
      // Finite measurements can still compose to infinity (1e308 twice over).
      if (!guess[i].matrix().allFinite()) {
        throw ParseError::in_file(path, "the edges compose to a non-finite pose of vertex " +
                                            std::to_string(graph.nodes[i].id) +
                                            " (measurements too large for an initial guess)");
      }
      graph.nodes[i].T_world_node = guess[i];
    }
  }
  return graph;
}

namespace {

void write_upper_triangular(std::ostream& out, const Eigen::Matrix<double, 6, 6>& m, int n) {
  for (int r = 0; r < n; ++r) {
    for (int c = r; c < n; ++c) out << ' ' << m(r, c);
  }
}

void write_pose3(std::ostream& out, const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d& t = T.translation();
  out << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z()
      << ' ' << q.w();
}

}  // namespace

void write_g2o(const std::string& path, const PoseGraph& graph) {
  if (const std::string err = validate(graph); !err.empty()) {
    throw std::invalid_argument("write_g2o: " + err);
  }
  data::write_file_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    const bool is3d = graph.dimension == 3;
    for (const PoseGraphNode& n : graph.nodes) {
      if (is3d) {
        out << "VERTEX_SE3:QUAT " << n.id << ' ';
        write_pose3(out, n.T_world_node);
      } else {
        const Eigen::Vector3d& t = n.T_world_node.translation();
        out << "VERTEX_SE2 " << n.id << ' ' << t.x() << ' ' << t.y() << ' '
            << yaw_of(n.T_world_node);
      }
      out << '\n';
    }
    for (const PoseGraphEdge& e : graph.edges) {
      const int a = graph.nodes[e.from].id;
      const int b = graph.nodes[e.to].id;
      if (is3d) {
        out << "EDGE_SE3:QUAT " << a << ' ' << b << ' ';
        write_pose3(out, e.T_from_to);
      } else {
        const Eigen::Vector3d& t = e.T_from_to.translation();
        out << "EDGE_SE2 " << a << ' ' << b << ' ' << t.x() << ' ' << t.y() << ' '
            << yaw_of(e.T_from_to);
      }
      write_upper_triangular(out, e.information, is3d ? 6 : 3);
      out << '\n';
    }
  });
}

}  // namespace strata::estimation
