#include "harness/pictures/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/numbers.hpp"

namespace kinsim::harness {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

namespace {

/// 1, 2 or 5 times a power of ten, about `count` ticks over [lo, hi].
double tick_step(double lo, double hi, int count) {
  const double raw = (hi - lo) / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string number(double v) {
  return general(std::abs(v) < 1e-12 ? 0.0 : v);
}

/// The plot's data range and where it lands on the page.
struct PlotArea {
  static constexpr int left = 70, right = 250, top = 40, bottom = 55;
  bool log_y = false;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  double pw = 0, ph = 0;  ///< the plotting area's width and height

  /// On a log axis everything below works on log10(y).
  double value(double y) const {
    return log_y ? (y > 0 ? std::log10(y) : std::numeric_limits<double>::quiet_NaN()) : y;
  }
  double X(double x) const { return left + (x - x0) / (x1 - x0) * pw; }
  double Y(double y) const { return top + ph - (y - y0) / (y1 - y0) * ph; }
  bool shown(const PlotSeries& s, std::size_t i) const {
    return std::isfinite(s.x[i]) && std::isfinite(value(s.y[i]));
  }
};

/// The axes span the data (and markers); a log axis whole decades, a linear one from zero
/// with a 5% margin on top.
PlotArea plot_area(const Plot& plot, int width, int height) {
  PlotArea a;
  a.log_y = plot.log_y;
  double &x0 = a.x0, &x1 = a.x1, &y0 = a.y0, &y1 = a.y1;
  for (const PlotSeries& s : plot.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (a.shown(s, i)) {
        x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, a.value(s.y[i])), y1 = std::max(y1, a.value(s.y[i]));
      }
  for (const auto& m : plot.markers) x0 = std::min(x0, m.first), x1 = std::max(x1, m.first);
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  if (a.log_y) {  // whole decades
    y0 = std::floor(y0), y1 = std::max(std::ceil(y1), y0 + 1);
  } else {
    y0 = std::min(y0, 0.0);  // quantities here are magnitudes: show zero
    y1 += 0.05 * (y1 - y0);
  }
  a.pw = width - a.left - a.right, a.ph = height - a.top - a.bottom;
  return a;
}

/// Ticks as (position on the axis, label).
std::vector<std::pair<double, double>> y_ticks(const PlotArea& a) {
  std::vector<std::pair<double, double>> ticks;
  if (a.log_y) {
    for (double d = a.y0; d < a.y1 + 0.5; ++d)
      for (const double m : {1.0, 2.0, 5.0})
        if (d + std::log10(m) <= a.y1 + 1e-9)
          ticks.push_back({d + std::log10(m), m * std::pow(10, d)});
  } else {
    const double ys = tick_step(a.y0, a.y1, 6);
    for (double t = std::ceil(a.y0 / ys) * ys; t <= a.y1 + 1e-9 * ys; t += ys)
      ticks.push_back({t, t});
  }
  return ticks;
}

/// The grid lines and their labels, the frame and the axis labels.
void write_axes(std::ostream& o, const Plot& plot, const PlotArea& a, int height) {
  const int left = a.left, top = a.top;
  const double pw = a.pw, ph = a.ph;
  const double xs = tick_step(a.x0, a.x1, 8);
  for (double t = std::ceil(a.x0 / xs) * xs; t <= a.x1 + 1e-9 * xs; t += xs)
    o << "<line x1=\"" << a.X(t) << "\" y1=\"" << top << "\" x2=\"" << a.X(t) << "\" y2=\""
      << top + ph << "\" stroke=\"#eee\"/><text x=\"" << a.X(t) << "\" y=\"" << top + ph + 16
      << "\" text-anchor=\"middle\">" << number(t) << "</text>\n";
  for (const auto& [t, label] : y_ticks(a))
    o << "<line x1=\"" << left << "\" y1=\"" << a.Y(t) << "\" x2=\"" << left + pw << "\" y2=\""
      << a.Y(t) << "\" stroke=\"#eee\"/><text x=\"" << left - 6 << "\" y=\"" << a.Y(t) + 4
      << "\" text-anchor=\"end\">" << number(label) << "</text>\n";
  o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"#444\"/>\n"
    << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 14 << "\" text-anchor=\"middle\">"
    << xml_escape(plot.x_label) << "</text>\n"
    << "<text transform=\"translate(18," << top + ph / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(plot.y_label) << "</text>\n";
}

/// The vertical markers, their labels staggered so they never overlap.
void write_markers(std::ostream& o, const Plot& plot, const PlotArea& a) {
  const auto& markers = plot.markers;
  for (std::size_t k = 0; k < markers.size(); ++k)
    o << "<line x1=\"" << a.X(markers[k].first) << "\" y1=\"" << a.top << "\" x2=\""
      << a.X(markers[k].first) << "\" y2=\"" << a.top + a.ph
      << "\" stroke=\"#d62728\" stroke-dasharray=\"4 3\"/><text x=\"" << a.X(markers[k].first) + 3
      << "\" y=\"" << a.top + 12 + 13 * k << "\" fill=\"#d62728\" font-size=\"10\">"
      << xml_escape(markers[k].second) << "</text>\n";
}

/// One series (a polyline or markers) and its legend entry, the `legend`-th.
void write_series(std::ostream& o, const PlotSeries& s, const PlotArea& a, int legend) {
  std::ostringstream pts;
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!a.shown(s, i)) continue;
    if (s.line) {
      pts << a.X(s.x[i]) << "," << a.Y(a.value(s.y[i])) << " ";
    } else {
      o << "<circle cx=\"" << a.X(s.x[i]) << "\" cy=\"" << a.Y(a.value(s.y[i]))
        << "\" r=\"4\" fill=\"" << s.color << "\"/>\n";
    }
  }
  if (s.line)
    o << "<polyline fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"2\""
      << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"" << pts.str() << "\"/>\n";
  const double ly = a.top + 10 + 20 * legend;
  const double lx = a.left + a.pw + 12;
  if (s.line)
    o << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 22 << "\" y2=\"" << ly
      << "\" stroke=\"" << s.color << "\" stroke-width=\"2\""
      << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
  else
    o << "<circle cx=\"" << lx + 11 << "\" cy=\"" << ly << "\" r=\"4\" fill=\"" << s.color
      << "\"/>\n";
  o << "<text x=\"" << lx + 28 << "\" y=\"" << ly + 4 << "\">" << xml_escape(s.label)
    << "</text>\n";
}

}  // namespace

std::string Plot::svg(int width, int height) const {
  const PlotArea area = plot_area(*this, width, height);
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
    << xml_escape(title) << "</text>\n";
  write_axes(o, *this, area, height);
  write_markers(o, *this, area);
  int legend = 0;
  for (const PlotSeries& s : series) write_series(o, s, area, legend++);
  o << "</svg>\n";
  return o.str();
}

}  // namespace kinsim::harness
