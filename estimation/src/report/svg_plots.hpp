#pragma once
// Internal: the report's inline SVG plots. Plain strings, no dependencies.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace strata::estimation::detail {

/// Nodes from above (x right, y up, equal scale), consecutive nodes joined and coloured by
/// `value` per node (viridis-like, 0 to max), `extra_edges` (index pairs) drawn faint.
std::string svg_trajectory(const std::vector<Eigen::Vector2d>& xy, const std::vector<double>& value,
                           const std::vector<std::pair<std::size_t, std::size_t>>& extra_edges,
                           const std::string& value_label);

/// Histogram of chi-square values with the expected counts of the chi-square distribution of
/// `dof` (3 or 6) and marks at the given quantiles.
std::string svg_chi2_histogram(const std::vector<double>& chi2, int dof, double q95, double q99);

/// y over x as a polyline with axes, for the uncertainty along the trajectory.
std::string svg_line_plot(const std::vector<double>& x, const std::vector<double>& y,
                          const std::string& x_label, const std::string& y_label);

/// Escapes &, <, >, " for HTML text and attributes.
std::string html_escape(const std::string& s);

}  // namespace strata::estimation::detail
