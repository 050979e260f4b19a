#pragma once
// Internal: a small inline-SVG line plot with axes and ticks, for the run report.

#include <string>
#include <vector>

namespace strata::viewer::detail {

/// y over x as a polyline with dots, axes with round ticks, and axis labels. Non-finite points
/// are skipped; an empty series gives a plot that says so.
std::string svg_line_plot(const std::vector<double>& x, const std::vector<double>& y,
                          const std::string& x_label, const std::string& y_label);

}  // namespace strata::viewer::detail
