#pragma once
/// Line and scatter plots as standalone SVG: enough for validation reports a person opens in a
/// browser, with no plotting dependency.

#include <string>
#include <vector>

namespace kinsim::harness {

/// `s` with <, > and & written as entities: safe as SVG or HTML text.
std::string xml_escape(const std::string& s);

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  bool line = true;  ///< polyline; otherwise markers
  bool dashed = false;
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  /// Vertical marker lines (x, label), e.g. predicted edges.
  std::vector<std::pair<double, std::string>> markers;
  /// Logarithmic y axis (positive values only; ticks at 1, 2 and 5 times powers of ten), for
  /// timings that differ by orders of magnitude.
  bool log_y = false;
  /// The SVG document; axes span the data (and markers) with a small margin.
  std::string svg(int width = 820, int height = 440) const;
};

}  // namespace kinsim::harness
