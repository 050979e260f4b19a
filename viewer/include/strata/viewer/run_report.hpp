#pragma once
/// @file The report of a run: `report.html` in the output folder of `strata build-map` or
/// `strata explore`, one self-contained page that opens from disk.
///
/// Sections: a summary of the run; the 3D view of the map with the run replayed over it
/// (view_page.hpp); the coverage and the patch count over the distance travelled and over the
/// scans (from metrics.csv); the table of decisions (decisions.csv, every column); and the
/// pose-graph quality report of estimation (estimation::report_html), embedded as it is.
/// Parts whose files are missing say so instead.
///
/// The commands that produce runs call it last, once every other file of the run is written:
///
///     strata::viewer::write_run_report(out_dir);                 // reads out_dir/graph.g2o
///     // or, with the pose-graph report the command already made (say with a ground truth):
///     strata::viewer::RunReportOptions options;
///     options.pose_graph_html = strata::estimation::report_html(report);
///     options.state = [&](mapping::PatchRef p) { return /* exploration's state of p */; };
///     strata::viewer::write_run_report(out_dir, options);

#include <strata/mapping/exploration_state.hpp>
#include <strata/viewer/run_folder.hpp>
#include <strata/viewer/view_page.hpp>
#include <string>

namespace strata::viewer {

struct RunReportOptions {
  ViewParams view;                    ///< The embedded 3D view.
  mapping::ExplorationStateFn state;  ///< Patch states for the view's state colouring; empty: none.
  /// The pose-graph quality report as estimation::report_html() writes it. Empty: made from the
  /// folder's graph.g2o when there is one (its own poses, not optimised; ground_truth.tum
  /// compared when it has one pose per node); neither: the section says that there is none.
  std::string pose_graph_html;
  std::string title;  ///< Empty: the folder's name.
};

/// The report page of a run (as read_run() reads it).
/// @throws std::invalid_argument on invalid options.view, and data::ParseError naming the file
/// for a malformed graph.g2o.
std::string run_report_html(const RunData& run, const RunReportOptions& options = {});

/// Reads the run folder and writes `run_dir`/report.html atomically; returns the path written.
/// @throws what read_run() and run_report_html() throw.
std::string write_run_report(const std::string& run_dir, const RunReportOptions& options = {});

}  // namespace strata::viewer
