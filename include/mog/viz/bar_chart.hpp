#pragma once
// Grouped bar charts as SVG, for the experiments' figures.

#include <string>
#include <vector>

namespace mog::viz {

/// One series of a grouped bar chart: a value (and optional error half-width) per group.
struct BarSeries {
  std::string name;
  std::string color;
  std::vector<double> values;
  std::vector<double> errors;  ///< empty, or one per value
};

struct BarChart {
  std::string title;
  std::string y_label;
  std::vector<std::string> groups;  ///< labels along x
  std::vector<BarSeries> series;
  bool log_scale = false;           ///< log10 y axis (values must be > 0 to show)
};

/// The chart as a standalone SVG document, `width_px` x `height_px`.
std::string render_bar_chart_svg(const BarChart& chart, double width_px = 640.0, double height_px = 380.0);

/// Charts side by side in one SVG document.
std::string render_bar_charts_svg(const std::vector<BarChart>& charts, double width_px = 640.0,
                                  double height_px = 380.0);

}  // namespace mog::viz
