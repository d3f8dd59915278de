#include "host_tools/report/svg_plot.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace rvp::report {
namespace {

std::string num(double v, int decimals = 1) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

}  // namespace

std::string svg_line_plot(const SvgPlotSpec& spec, const std::vector<SvgSeries>& series) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const SvgSeries& s : series) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]); x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]); y1 = std::max(y1, s.y[i]);
    }
  }
  if (x0 > x1) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
  if (x1 - x0 < 1e-12) x1 = x0 + 1;
  if (y1 - y0 < 1e-12) { y0 -= 0.5; y1 += 0.5; }
  const double ml = 60, mr = 140, mt = 24, mb = 36;
  const double w = spec.width_px, h = spec.height_px;
  const double pw = w - ml - mr, ph = h - mt - mb;
  auto px = [&](double x) { return ml + (x - x0) / (x1 - x0) * pw; };
  auto py = [&](double y) { return mt + (1.0 - (y - y0) / (y1 - y0)) * ph; };
  std::string o;
  o += "<g font-family=\"sans-serif\" font-size=\"11\">\n";
  o += "<rect x=\"0\" y=\"0\" width=\"" + num(w, 0) + "\" height=\"" + num(h, 0) + "\" fill=\"white\"/>\n";
  o += "<text x=\"" + num(ml) + "\" y=\"15\" font-size=\"13\">" + escape(spec.title) + "</text>\n";
  o += "<rect x=\"" + num(ml) + "\" y=\"" + num(mt) + "\" width=\"" + num(pw) + "\" height=\"" + num(ph) +
       "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double fx = x0 + (x1 - x0) * i / 4.0, fy = y0 + (y1 - y0) * i / 4.0;
    o += "<text x=\"" + num(px(fx)) + "\" y=\"" + num(h - mb + 14) + "\" text-anchor=\"middle\">" + num(fx, 1) + "</text>\n";
    o += "<text x=\"" + num(ml - 4) + "\" y=\"" + num(py(fy) + 4) + "\" text-anchor=\"end\">" + num(fy, 2) + "</text>\n";
    o += "<line x1=\"" + num(ml) + "\" x2=\"" + num(ml + pw) + "\" y1=\"" + num(py(fy)) + "\" y2=\"" + num(py(fy)) +
         "\" stroke=\"#eee\"/>\n";
  }
  o += "<text x=\"" + num(ml + pw / 2) + "\" y=\"" + num(h - 4) + "\" text-anchor=\"middle\">" + escape(spec.x_label) + "</text>\n";
  o += "<text x=\"12\" y=\"" + num(mt + ph / 2) + "\" transform=\"rotate(-90 12 " + num(mt + ph / 2) +
       ")\" text-anchor=\"middle\">" + escape(spec.y_label) + "</text>\n";
  int legend = 0;
  for (const SvgSeries& s : series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    const size_t stride = std::max<size_t>(1, (n + spec.max_points - 1) / std::max<size_t>(1, spec.max_points));
    o += "<polyline fill=\"none\" stroke-width=\"1\" stroke=\"" + s.colour + "\" points=\"";
    for (size_t i = 0; i < n; i += stride) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      o += num(px(s.x[i])) + "," + num(py(s.y[i])) + " ";
    }
    o += "\"/>\n";
    const double ly = mt + 12 + 16 * legend++;
    o += "<line x1=\"" + num(w - mr + 8) + "\" x2=\"" + num(w - mr + 28) + "\" y1=\"" + num(ly) + "\" y2=\"" + num(ly) +
         "\" stroke=\"" + s.colour + "\" stroke-width=\"2\"/>\n";
    o += "<text x=\"" + num(w - mr + 32) + "\" y=\"" + num(ly + 4) + "\">" + escape(s.name) + "</text>\n";
  }
  o += "</g>\n";
  return o;
}

std::string svg_stack(const std::vector<std::string>& plots, int width_px, int height_px_each) {
  std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                  std::to_string(width_px) + "\" height=\"" +
                  std::to_string(height_px_each * static_cast<int>(plots.size())) + "\">\n";
  for (size_t i = 0; i < plots.size(); ++i) {
    o += "<g transform=\"translate(0 " + std::to_string(height_px_each * static_cast<int>(i)) + ")\">\n" + plots[i] + "</g>\n";
  }
  o += "</svg>\n";
  return o;
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!f) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
}

}  // namespace rvp::report
