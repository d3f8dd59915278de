// SvgPlot: a tiny line-plot writer (SVG 1.1, no dependencies) for fit reports: one plot with
// x/y axes, tick labels, a title and a few named series as polylines. Host only.
// Output is a pure function of the inputs (fixed number formatting): same data, same bytes.
// Complexity O(points) / Allocates the document / not thread-safe per instance.
#pragma once
#include <string>
#include <vector>

namespace rvp::report {

struct SvgSeries {
  std::string name;
  std::string colour;  // SVG colour, e.g. "#1f77b4"
  std::vector<double> x;
  std::vector<double> y;
};

struct SvgPlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width_px = 900;
  int height_px = 300;
  size_t max_points = 2000;  // per series; longer series are decimated (every n-th point)
};

std::string svg_line_plot(const SvgPlotSpec& spec, const std::vector<SvgSeries>& series);

// Several plots stacked vertically in one document.
std::string svg_stack(const std::vector<std::string>& plots, int width_px, int height_px_each);

void write_text_file(const std::string& path, const std::string& text);  // throws on error

}  // namespace rvp::report
