#include "harness/pictures/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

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
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

}  // namespace

std::string Plot::svg(int width, int height) const {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  /// On a log axis everything below works on log10(y).
  auto value = [&](double y) {
    return log_y ? (y > 0 ? std::log10(y) : std::numeric_limits<double>::quiet_NaN()) : y;
  };
  for (const PlotSeries& s : series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(value(s.y[i]))) {
        x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, value(s.y[i])), y1 = std::max(y1, value(s.y[i]));
      }
  for (const auto& m : markers) x0 = std::min(x0, m.first), x1 = std::max(x1, m.first);
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  if (log_y) {  // whole decades
    y0 = std::floor(y0), y1 = std::max(std::ceil(y1), y0 + 1);
  } else {
    y0 = std::min(y0, 0.0);  // quantities here are magnitudes: show zero
    y1 += 0.05 * (y1 - y0);
  }
  const int left = 70, right = 250, top = 40, bottom = 55;
  const double pw = width - left - right, ph = height - top - bottom;
  auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return top + ph - (y - y0) / (y1 - y0) * ph; };
  /// Ticks as (position on the axis, label).
  std::vector<std::pair<double, double>> y_ticks;
  if (log_y) {
    for (double d = y0; d < y1 + 0.5; ++d)
      for (const double m : {1.0, 2.0, 5.0})
        if (d + std::log10(m) <= y1 + 1e-9)
          y_ticks.push_back({d + std::log10(m), m * std::pow(10, d)});
  } else {
    const double ys = tick_step(y0, y1, 6);
    for (double t = std::ceil(y0 / ys) * ys; t <= y1 + 1e-9 * ys; t += ys)
      y_ticks.push_back({t, t});
  }

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
    << xml_escape(title) << "</text>\n";
  const double xs = tick_step(x0, x1, 8);
  for (double t = std::ceil(x0 / xs) * xs; t <= x1 + 1e-9 * xs; t += xs)
    o << "<line x1=\"" << X(t) << "\" y1=\"" << top << "\" x2=\"" << X(t) << "\" y2=\"" << top + ph
      << "\" stroke=\"#eee\"/><text x=\"" << X(t) << "\" y=\"" << top + ph + 16
      << "\" text-anchor=\"middle\">" << number(t) << "</text>\n";
  for (const auto& [t, label] : y_ticks)
    o << "<line x1=\"" << left << "\" y1=\"" << Y(t) << "\" x2=\"" << left + pw << "\" y2=\""
      << Y(t) << "\" stroke=\"#eee\"/><text x=\"" << left - 6 << "\" y=\"" << Y(t) + 4
      << "\" text-anchor=\"end\">" << number(label) << "</text>\n";
  o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"#444\"/>\n"
    << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 14 << "\" text-anchor=\"middle\">"
    << xml_escape(x_label) << "</text>\n"
    << "<text transform=\"translate(18," << top + ph / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(y_label) << "</text>\n";
  for (std::size_t k = 0; k < markers.size(); ++k)  // labels staggered so they never overlap
    o << "<line x1=\"" << X(markers[k].first) << "\" y1=\"" << top << "\" x2=\""
      << X(markers[k].first) << "\" y2=\"" << top + ph
      << "\" stroke=\"#d62728\" stroke-dasharray=\"4 3\"/><text x=\"" << X(markers[k].first) + 3
      << "\" y=\"" << top + 12 + 13 * k << "\" fill=\"#d62728\" font-size=\"10\">"
      << xml_escape(markers[k].second) << "</text>\n";
  int legend = 0;
  for (const PlotSeries& s : series) {
    std::ostringstream pts;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(value(s.y[i]))) continue;
      if (s.line) {
        pts << X(s.x[i]) << "," << Y(value(s.y[i])) << " ";
      } else {
        o << "<circle cx=\"" << X(s.x[i]) << "\" cy=\"" << Y(value(s.y[i])) << "\" r=\"4\" fill=\""
          << s.color << "\"/>\n";
      }
    }
    if (s.line)
      o << "<polyline fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"2\""
        << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"" << pts.str() << "\"/>\n";
    const double ly = top + 10 + 20 * legend++;
    const double lx = left + pw + 12;
    if (s.line)
      o << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 22 << "\" y2=\"" << ly
        << "\" stroke=\"" << s.color << "\" stroke-width=\"2\""
        << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
    else
      o << "<circle cx=\"" << lx + 11 << "\" cy=\"" << ly << "\" r=\"4\" fill=\"" << s.color
        << "\"/>\n";
    o << "<text x=\"" << lx + 28 << "\" y=\"" << ly + 4 << "\">" << xml_escape(s.label) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace kinsim::harness
