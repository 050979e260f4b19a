#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <strata/data/atomic_file.hpp>
#include <strata/estimation/g2o_io.hpp>
#include <strata/estimation/pose_graph_report.hpp>
#include <strata/mapping/map_stats.hpp>
#include <strata/viewer/run_report.hpp>

#include "html_text.hpp"
#include "svg_plot.hpp"

namespace strata::viewer {
namespace {

namespace fs = std::filesystem;
using detail::html_escape;

std::string fmt(double v, const char* f = "%.4g") {
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void row(std::ostringstream& o, const std::string& k, const std::string& v) {
  o << "<tr><th>" << html_escape(k) << "</th><td>" << html_escape(v) << "</td></tr>\n";
}

double travelled(const data::Trajectory& t) {
  double d = 0;
  for (std::size_t i = 1; i < t.poses.size(); ++i)
    d += (t.poses[i].position - t.poses[i - 1].position).norm();
  return d;
}

void summary(std::ostringstream& o, const RunData& run) {
  const mapping::MapStats s = mapping::compute_stats(run.map);
  o << "<h2>Summary</h2>\n<table>\n";
  row(o, "folder", run.dir);
  row(o, "map",
      std::to_string(s.patches) + " patches (" + std::to_string(s.vertical) + " vertical) in " +
          std::to_string(s.cells) + " cells of " + fmt(run.map.resolution(), "%g") + " m");
  row(o, "map bounds [m]",
      "x " + fmt(s.min.x(), "%.2f") + " .. " + fmt(s.max.x(), "%.2f") + ", y " +
          fmt(s.min.y(), "%.2f") + " .. " + fmt(s.max.y(), "%.2f") + ", z " +
          fmt(s.min.z(), "%.2f") + " .. " + fmt(s.max.z(), "%.2f"));
  if (run.trajectory) {
    row(o, "scans", std::to_string(run.trajectory->poses.size()));
    row(o, "distance between scan poses [m]", fmt(travelled(*run.trajectory), "%.2f"));
  }
  row(o, "ground truth",
      run.ground_truth
          ? "ground_truth.tum, " + std::to_string(run.ground_truth->poses.size()) + " poses"
          : "none");
  if (!run.decisions.empty()) {
    double seconds = 0;
    for (const Decision& d : run.decisions) seconds += d.seconds;
    row(o, "decisions",
        std::to_string(run.decisions.size()) + ", " + fmt(seconds, "%.3f") + " s computing");
  }
  if (run.metrics && !run.metrics->rows.empty()) {
    const std::size_t last = run.metrics->rows.size() - 1;
    for (const char* c : {"distance", "scans", "viewpoints", "patches", "coverage", "time"})
      row(o, std::string("final ") + c + " (metrics.csv)",
          fmt(run.metrics->number(last, c), "%.6g"));
  }
  o << "</table>\n";
}

void progress(std::ostringstream& o, const RunData& run) {
  o << "<h2>Progress</h2>\n";
  if (!run.metrics) {
    o << "<p class=\"note\">This run has no metrics.csv.</p>\n";
    return;
  }
  auto column = [&](const char* name) {
    std::vector<double> v;
    for (std::size_t r = 0; r < run.metrics->rows.size(); ++r)
      v.push_back(run.metrics->number(r, name));
    return v;
  };
  const std::vector<double> distance = column("distance"), scans = column("scans");
  const std::vector<double> coverage = column("coverage"), patches = column("patches");
  o << "<p class=\"note\">From metrics.csv, one row per scan.</p>\n<div class=\"plots\">\n";
  o << "<figure>" << detail::svg_line_plot(distance, coverage, "distance travelled [m]", "coverage")
    << "<figcaption>coverage over distance</figcaption></figure>\n";
  o << "<figure>" << detail::svg_line_plot(scans, coverage, "scans", "coverage")
    << "<figcaption>coverage over scans</figcaption></figure>\n";
  o << "<figure>" << detail::svg_line_plot(distance, patches, "distance travelled [m]", "patches")
    << "<figcaption>patches over distance</figcaption></figure>\n";
  o << "<figure>" << detail::svg_line_plot(scans, patches, "scans", "patches")
    << "<figcaption>patches over scans</figcaption></figure>\n</div>\n";
}

void decisions(std::ostringstream& o, const RunData& run) {
  o << "<h2>Decisions</h2>\n";
  if (!run.decisions_table) {
    o << "<p class=\"note\">This run has no decisions.csv (a map built from logged scans).</p>\n";
    return;
  }
  o << "<p class=\"note\">decisions.csv as written: (x, y, z) is the chosen viewpoint in the map "
       "frame, scan the last scan before the decision, utility paper eq. 4.</p>\n<table "
       "class=\"data\">\n<tr>";
  for (const std::string& c : run.decisions_table->columns)
    o << "<th>" << html_escape(c) << "</th>";
  o << "</tr>\n";
  for (const auto& r : run.decisions_table->rows) {
    o << "<tr>";
    for (const std::string& cell : r) o << "<td>" << html_escape(cell) << "</td>";
    o << "</tr>\n";
  }
  o << "</table>\n";
}

/// estimation's report of graph.g2o, or empty when the folder has none.
std::string pose_graph_report(const RunData& run) {
  const fs::path graph = fs::path(run.dir) / "graph.g2o";
  if (run.dir.empty() || !fs::exists(graph)) return {};
  const estimation::PoseGraph g = estimation::read_g2o(graph.string());
  std::optional<std::vector<Eigen::Isometry3d>> truth;
  if (run.ground_truth && run.ground_truth->poses.size() == g.nodes.size()) {
    truth.emplace();
    for (const data::StampedPose& p : run.ground_truth->poses) truth->push_back(p.T_world_body());
  }
  return estimation::report_html(estimation::make_report(g, {}, truth));
}

void pose_graph(std::ostringstream& o, const RunData& run, const RunReportOptions& options) {
  o << "<h2>Pose graph</h2>\n";
  const std::string html =
      options.pose_graph_html.empty() ? pose_graph_report(run) : options.pose_graph_html;
  if (html.empty()) {
    o << "<p class=\"note\">This run has no graph.g2o.</p>\n";
    return;
  }
  // The report is a page of its own; srcdoc keeps its styles to itself and needs no file.
  o << "<iframe class=\"pose-graph\" title=\"pose-graph report\" srcdoc=\"" << html_escape(html)
    << "\" "
       "onload=\"this.style.height=(this.contentDocument.documentElement.scrollHeight+20)+'px'\"></"
       "iframe>\n";
}

}  // namespace

std::string run_report_html(const RunData& run, const RunReportOptions& options) {
  std::string title = options.title;
  if (title.empty()) title = fs::path(run.dir).lexically_normal().filename().string();
  if (title.empty()) title = "run";
  ViewContent content;
  content.map = &run.map;
  content.run = &run;
  content.state = options.state;
  content.title = title;
  const ViewParts view = view_parts(content, options.view);
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>strata run: "
    << html_escape(title) << "</title>\n"
    << view.head
    << "<style>\nbody{font-family:sans-serif;max-width:1200px;margin:1.5em auto;padding:0 "
       "1em;color:#222}\n"
       "table{border-collapse:collapse;margin:0.5em 0}th,td{border:1px solid #ccc;padding:3px "
       "8px;text-align:left}"
       "th{background:#f3f3f3}table.data td{text-align:right;font-variant-numeric:tabular-nums}"
       ".note{color:#555;font-size:90%}.plots{display:flex;flex-wrap:wrap;gap:8px}figure{margin:0}"
       "figcaption{text-align:center;color:#444;font-size:90%}"
       "iframe.pose-graph{width:100%;height:1600px;border:1px solid "
       "#ccc}\n</style>\n</head><body>\n"
    << "<h1>Run " << html_escape(title) << "</h1>\n";
  summary(o, run);
  o << "<h2>Map and run in 3D</h2>\n<p class=\"note\">Drag to orbit, right-drag to pan, wheel to "
       "zoom; "
       "the slider replays the run decision by decision.</p>\n"
    << view.body;
  progress(o, run);
  decisions(o, run);
  pose_graph(o, run, options);
  o << "</body></html>\n";
  return o.str();
}

std::string write_run_report(const std::string& run_dir, const RunReportOptions& options) {
  const RunData run = read_run(run_dir);
  const std::string path = (fs::path(run_dir) / "report.html").string();
  data::write_file_atomically(path, run_report_html(run, options));
  return path;
}

}  // namespace strata::viewer
