#include "svg_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace strata::estimation::detail {
namespace {

constexpr double kW = 640.0, kH = 420.0, kMargin = 48.0;

std::string fmt(double v, const char* f = "%.1f") {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A viridis-like ramp through five stops, t in [0, 1].
std::string colour(double t) {
  static const double stops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                static_cast<int>(stops[i][0] + f * (stops[i + 1][0] - stops[i][0])),
                static_cast<int>(stops[i][1] + f * (stops[i + 1][1] - stops[i][1])),
                static_cast<int>(stops[i][2] + f * (stops[i + 1][2] - stops[i][2])));
  return buf;
}

double chi2_pdf(double x, int dof) {
  if (x <= 0.0) return 0.0;
  if (dof == 6) return x * x * std::exp(-0.5 * x) / 16.0;
  return std::sqrt(x) * std::exp(-0.5 * x) / std::sqrt(2.0 * M_PI);  // dof 3
}

std::string open_svg(double w, double h) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(w, "%.0f") + "\" height=\"" +
         fmt(h, "%.0f") + "\" viewBox=\"0 0 " + fmt(w, "%.0f") + " " + fmt(h, "%.0f") +
         "\" font-family=\"sans-serif\" font-size=\"11\">\n";
}

}  // namespace

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string svg_trajectory(const std::vector<Eigen::Vector2d>& xy, const std::vector<double>& value,
                           const std::vector<std::pair<std::size_t, std::size_t>>& extra_edges,
                           const std::string& value_label) {
  const double size = 560.0;
  std::ostringstream o;
  o << open_svg(size + 90.0, size + 20.0);
  if (xy.empty()) return o.str() + "<text x=\"10\" y=\"20\">no nodes</text></svg>\n";
  Eigen::Vector2d lo = xy[0], hi = xy[0];
  for (const auto& p : xy) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-9});
  const double s = (size - 20.0) / span;
  auto X = [&](const Eigen::Vector2d& p) { return fmt(10.0 + (p.x() - lo.x()) * s); };
  auto Y = [&](const Eigen::Vector2d& p) { return fmt(size - 10.0 - (p.y() - lo.y()) * s); };
  double vmax = 0.0;
  for (double v : value) vmax = std::max(vmax, std::isfinite(v) ? v : 0.0);
  o << "<g stroke=\"#999\" stroke-opacity=\"0.25\" stroke-width=\"0.5\">\n";
  for (const auto& [a, b] : extra_edges) {
    o << "<line x1=\"" << X(xy[a]) << "\" y1=\"" << Y(xy[a]) << "\" x2=\"" << X(xy[b]) << "\" y2=\""
      << Y(xy[b]) << "\"/>\n";
  }
  o << "</g>\n<g stroke-width=\"1.5\" stroke-linecap=\"round\">\n";
  for (std::size_t i = 0; i + 1 < xy.size(); ++i) {
    const double v = 0.5 * (value[i] + value[i + 1]);
    o << "<line x1=\"" << X(xy[i]) << "\" y1=\"" << Y(xy[i]) << "\" x2=\"" << X(xy[i + 1])
      << "\" y2=\"" << Y(xy[i + 1]) << "\" stroke=\"" << colour(vmax > 0 ? v / vmax : 0.0)
      << "\"/>\n";
  }
  o << "</g>\n";
  for (int k = 0; k < 20; ++k) {  // colour bar
    o << "<rect x=\"" << size + 10 << "\" y=\"" << fmt(30.0 + (19 - k) * 20.0)
      << "\" width=\"16\" height=\"20\" fill=\"" << colour(k / 19.0) << "\"/>\n";
  }
  o << "<text x=\"" << size + 30 << "\" y=\"40\">" << fmt(vmax, "%.3g") << "</text>\n";
  o << "<text x=\"" << size + 30 << "\" y=\"430\">0</text>\n";
  o << "<text x=\"" << size + 5 << "\" y=\"20\">" << html_escape(value_label) << "</text>\n";
  o << "<text x=\"10\" y=\"" << size + 15 << "\">x to the right, y up; 1 m = " << fmt(s, "%.3g")
    << " px</text>\n</svg>\n";
  return o.str();
}

std::string svg_chi2_histogram(const std::vector<double>& chi2, int dof, double q95, double q99) {
  std::ostringstream o;
  o << open_svg(kW, kH);
  const int bins = 40;
  // Up to twice the 99% quantile (the rest in the last bin); zoomed in on the data when it all
  // lies far below the quantiles, as on graphs whose information overstates the noise.
  std::vector<double> sorted = chi2;
  std::sort(sorted.begin(), sorted.end());
  const double p999 = sorted.empty() ? 0.0 : sorted[(sorted.size() - 1) * 999 / 1000];
  const double top = std::max(std::min(2.0 * q99, 1.25 * p999), 1e-12);
  std::vector<double> count(bins, 0.0);
  // The bin in double first: c / top can exceed an int when nearly all edges fit exactly.
  for (double c : chi2) {
    const double bin = std::min<double>(bins - 1, std::max(0.0, c) / top * bins);
    count[static_cast<std::size_t>(bin >= 0.0 ? bin : 0.0)] += 1.0;
  }
  const double bw = top / bins, n = static_cast<double>(chi2.size());
  double cmax = 1.0;
  for (int b = 0; b < bins; ++b)
    cmax = std::max({cmax, count[b], n * bw * chi2_pdf((b + 0.5) * bw, dof)});
  const double pw = kW - 2 * kMargin, ph = kH - 2 * kMargin;
  auto X = [&](double x) { return kMargin + x / top * pw; };
  auto Y = [&](double c) { return kH - kMargin - c / cmax * ph; };
  for (int b = 0; b < bins; ++b) {
    o << "<rect x=\"" << fmt(X(b * bw)) << "\" y=\"" << fmt(Y(count[b])) << "\" width=\""
      << fmt(pw / bins - 1) << "\" height=\"" << fmt(kH - kMargin - Y(count[b]))
      << "\" fill=\"#3b528b\"/>\n";
  }
  o << "<polyline fill=\"none\" stroke=\"#e66101\" stroke-width=\"2\" points=\"";
  for (int k = 0; k <= 200; ++k) {
    const double x = top * k / 200.0;
    o << fmt(X(x)) << ',' << fmt(Y(n * bw * chi2_pdf(x, dof))) << ' ';
  }
  o << "\"/>\n";
  if (q95 > top) {
    o << "<text x=\"" << kW - kMargin - 250 << "\" y=\"" << kMargin + 10
      << "\">the 95% and 99% quantiles lie beyond the axis</text>\n";
  }
  for (const auto& [q, name] : {std::pair<double, const char*>{q95, "95%"}, {q99, "99%"}}) {
    if (q > top) continue;
    o << "<line x1=\"" << fmt(X(q)) << "\" x2=\"" << fmt(X(q)) << "\" y1=\"" << kMargin
      << "\" y2=\"" << kH - kMargin << "\" stroke=\"#d7191c\" stroke-dasharray=\"4 3\"/><text x=\""
      << fmt(X(q) + 3) << "\" y=\"" << kMargin + 10 << "\">" << name << "</text>\n";
  }
  o << "<line x1=\"" << kMargin << "\" y1=\"" << kH - kMargin << "\" x2=\"" << kW - kMargin
    << "\" y2=\"" << kH - kMargin << "\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    o << "<text x=\"" << fmt(X(top * k / 4) - 8) << "\" y=\"" << kH - kMargin + 15 << "\">"
      << fmt(top * k / 4, "%.3g") << "</text>\n";
  }
  o << "<text x=\"" << kMargin << "\" y=\"" << kH - 10 << "\">chi-square per edge (" << dof
    << " dof; the last bin also holds all above " << fmt(top, "%.3g")
    << "); bars: edges, line: expected</text>\n";
  o << "<text x=\"4\" y=\"" << kMargin - 8 << "\">edges per bin (max " << fmt(cmax, "%.0f")
    << ")</text>\n</svg>\n";
  return o.str();
}

std::string svg_line_plot(const std::vector<double>& x, const std::vector<double>& y,
                          const std::string& x_label, const std::string& y_label) {
  std::ostringstream o;
  o << open_svg(kW, kH);
  if (x.empty()) return o.str() + "<text x=\"10\" y=\"20\">no data</text></svg>\n";
  const double xmax = std::max(*std::max_element(x.begin(), x.end()), 1e-9);
  const double ymax = std::max(*std::max_element(y.begin(), y.end()), 1e-9);
  const double pw = kW - 2 * kMargin, ph = kH - 2 * kMargin;
  o << "<polyline fill=\"none\" stroke=\"#21918c\" stroke-width=\"2\" points=\"";
  for (std::size_t i = 0; i < x.size(); ++i) {
    o << fmt(kMargin + x[i] / xmax * pw) << ',' << fmt(kH - kMargin - y[i] / ymax * ph) << ' ';
  }
  o << "\"/>\n<path d=\"M" << kMargin << ' ' << kMargin << " V" << kH - kMargin << " H"
    << kW - kMargin << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << kMargin << "\" y=\"" << kH - 10 << "\">" << html_escape(x_label) << " (0 to "
    << fmt(xmax, "%.0f") << ")</text>\n<text x=\"4\" y=\"" << kMargin - 8 << "\">"
    << html_escape(y_label) << " (0 to " << fmt(ymax, "%.3g") << ")</text>\n</svg>\n";
  return o.str();
}

}  // namespace strata::estimation::detail
