#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "html_text.hpp"

namespace strata::viewer::detail {
namespace {

constexpr double kWidth = 440, kHeight = 250, kLeft = 62, kRight = 14, kTop = 12, kBottom = 44;

/// Round tick values (1, 2 or 5 times a power of ten apart, whole numbers for counts) covering
/// [lo, hi].
std::vector<double> ticks(double lo, double hi, bool whole) {
  const double raw = whole ? std::max(1.0, (hi - lo) / 5.0) : (hi - lo) / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * p;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  }
  std::vector<double> out;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    out.push_back(v);
  return out;
}

std::string label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, std::abs(v) >= 1e4 ? "%.0f" : "%.4g", std::abs(v) < 1e-12 ? 0.0 : v);
  return b;
}

bool all_whole(const std::vector<std::pair<double, double>>& pts, bool first) {
  for (const auto& p : pts) {
    const double v = first ? p.first : p.second;
    if (v != std::floor(v)) return false;
  }
  return true;
}

}  // namespace

std::string svg_line_plot(const std::vector<double>& x, const std::vector<double>& y,
                          const std::string& x_label, const std::string& y_label) {
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i])) pts.emplace_back(x[i], y[i]);
  }
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  if (pts.empty()) {
    o << "<text x=\"" << kWidth / 2 << "\" y=\"" << kHeight / 2
      << "\" text-anchor=\"middle\">no data</text></svg>\n";
    return o.str();
  }
  double x0 = pts[0].first, x1 = x0, y0 = pts[0].second, y1 = y0;
  for (const auto& [a, b] : pts) {
    x0 = std::min(x0, a), x1 = std::max(x1, a), y0 = std::min(y0, b), y1 = std::max(y1, b);
  }
  y0 = std::min(y0, 0.0);  // counts and shares start at 0
  if (x1 - x0 < 1e-12) x1 = x0 + 1;
  if (y1 - y0 < 1e-12) y1 = y0 + 1;
  const double w = kWidth - kLeft - kRight, h = kHeight - kTop - kBottom;
  auto sx = [&](double v) { return kLeft + (v - x0) / (x1 - x0) * w; };
  auto sy = [&](double v) { return kTop + h - (v - y0) / (y1 - y0) * h; };
  o << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << w << "\" height=\"" << h
    << "\" fill=\"#fafafa\" stroke=\"#999\"/>\n";
  for (double t : ticks(x0, x1, all_whole(pts, true))) {
    o << "<line x1=\"" << sx(t) << "\" x2=\"" << sx(t) << "\" y1=\"" << kTop + h << "\" y2=\""
      << kTop + h + 4 << "\" stroke=\"#333\"/><text x=\"" << sx(t) << "\" y=\"" << kTop + h + 16
      << "\" text-anchor=\"middle\">" << label(t) << "</text>\n";
  }
  for (double t : ticks(y0, y1, all_whole(pts, false))) {
    o << "<line x1=\"" << kLeft - 4 << "\" x2=\"" << kLeft + w << "\" y1=\"" << sy(t) << "\" y2=\""
      << sy(t) << "\" stroke=\"#e4e4e4\"/><text x=\"" << kLeft - 6 << "\" y=\"" << sy(t) + 4
      << "\" text-anchor=\"end\">" << label(t) << "</text>\n";
  }
  o << "<polyline fill=\"none\" stroke=\"#0072b2\" stroke-width=\"2\" points=\"";
  for (const auto& [a, b] : pts) o << sx(a) << ',' << sy(b) << ' ';
  o << "\"/>\n";
  if (pts.size() <= 200) {
    for (const auto& [a, b] : pts)
      o << "<circle cx=\"" << sx(a) << "\" cy=\"" << sy(b) << "\" r=\"2.5\" fill=\"#0072b2\"/>";
    o << "\n";
  }
  o << "<text x=\"" << kLeft + w / 2 << "\" y=\"" << kHeight - 8 << "\" text-anchor=\"middle\">"
    << html_escape(x_label) << "</text>\n<text transform=\"translate(14," << kTop + h / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << html_escape(y_label) << "</text>\n</svg>\n";
  return o.str();
}

}  // namespace strata::viewer::detail
