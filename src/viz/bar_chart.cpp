#include "mog/viz/bar_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mog/viz/svg.hpp"

namespace mog::viz {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// one chart drawn into `body` with its top left corner at (x0, y0).
void draw_chart(const BarChart& c, double x0, double y0, double w, double h, std::string& body) {
  const double left = x0 + 64.0, right = x0 + w - 16.0, top = y0 + 40.0, bottom = y0 + h - 56.0;
  double lo = c.log_scale ? std::numeric_limits<double>::infinity() : 0.0;
  double hi = 0.0;
  for (const BarSeries& s : c.series) {
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      const double e = i < s.errors.size() ? s.errors[i] : 0.0;
      hi = std::max(hi, s.values[i] + e);
      if (c.log_scale && s.values[i] > 0.0) lo = std::min(lo, s.values[i]);
    }
  }
  if (c.log_scale) {
    // a decade boundary strictly below the smallest bar, so every bar shows.
    lo = std::isfinite(lo) ? std::pow(10.0, std::floor(std::log10(0.999 * lo))) : 1e-3;
    hi = std::pow(10.0, std::ceil(std::log10(std::max(hi, lo * 10.0))));
  } else {
    hi = hi > 0.0 ? hi * 1.1 : 1.0;
  }
  const auto y_of = [&](double v) {
    if (c.log_scale) {
      const double t = (std::log10(std::max(v, lo)) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
      return bottom - t * (bottom - top);
    }
    return bottom - (v / hi) * (bottom - top);
  };
  body += "<text x=\"" + num(x0 + w / 2) + "\" y=\"" + num(y0 + 22) + "\" font-size=\"15\" text-anchor=\"middle\">" +
          xml_escape(c.title) + "</text>\n";
  body += "<text x=\"" + num(x0 + 16) + "\" y=\"" + num((top + bottom) / 2) +
          "\" font-size=\"12\" text-anchor=\"middle\" transform=\"rotate(-90 " + num(x0 + 16) + " " +
          num((top + bottom) / 2) + ")\">" + xml_escape(c.y_label) + "</text>\n";
  // y ticks: decades on a log axis, five steps otherwise.
  std::vector<double> ticks;
  // (counted by an integer, the ticks the same values: at most 64 of them)
  constexpr int kMaxTicks = 64;
  if (c.log_scale) {
    double t = lo;
    for (int k = 0; k < kMaxTicks && t <= hi * 1.0001; ++k, t *= 10.0) ticks.push_back(t);
  } else {
    const double step = std::pow(10.0, std::floor(std::log10(hi / 5.0)));
    const double nice = hi / step > 25 ? 5 * step : hi / step > 10 ? 2 * step : step;
    double t = 0.0;
    for (int k = 0; k < kMaxTicks && t <= hi * 1.0001; ++k, t += nice) ticks.push_back(t);
  }
  for (const double t : ticks) {
    const double y = y_of(t);
    body += "<line x1=\"" + num(left) + "\" y1=\"" + num(y) + "\" x2=\"" + num(right) + "\" y2=\"" + num(y) +
            "\" stroke=\"#e5e5e5\"/>\n";
    body += "<text x=\"" + num(left - 6) + "\" y=\"" + num(y + 4) + "\" font-size=\"11\" text-anchor=\"end\">" +
            tick_label(t) + "</text>\n";
  }
  body += "<line x1=\"" + num(left) + "\" y1=\"" + num(bottom) + "\" x2=\"" + num(right) + "\" y2=\"" + num(bottom) +
          "\" stroke=\"#333\"/>\n";
  const std::size_t groups = c.groups.size();
  const std::size_t series = std::max<std::size_t>(1, c.series.size());
  const double group_w = (right - left) / static_cast<double>(std::max<std::size_t>(1, groups));
  const double bar_w = 0.8 * group_w / static_cast<double>(series);
  for (std::size_t g = 0; g < groups; ++g) {
    const double gx = left + group_w * static_cast<double>(g) + 0.1 * group_w;
    body += "<text x=\"" + num(left + group_w * (static_cast<double>(g) + 0.5)) + "\" y=\"" + num(bottom + 16) +
            "\" font-size=\"12\" text-anchor=\"middle\">" + xml_escape(c.groups[g]) + "</text>\n";
    for (std::size_t k = 0; k < c.series.size(); ++k) {
      const BarSeries& s = c.series[k];
      if (g >= s.values.size()) continue;
      const double x = gx + bar_w * static_cast<double>(k);
      const double y = y_of(s.values[g]);
      body += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(bar_w * 0.92) + "\" height=\"" +
              num(std::max(0.0, bottom - y)) + "\" fill=\"" + xml_escape(s.color) + "\"/>\n";
      if (g < s.errors.size() && s.errors[g] > 0.0) {
        const double cx = x + 0.46 * bar_w;
        const double y1 = y_of(s.values[g] - s.errors[g]);
        const double y2 = y_of(s.values[g] + s.errors[g]);
        body += "<line x1=\"" + num(cx) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(cx) + "\" y2=\"" + num(y2) +
                "\" stroke=\"#111\" stroke-width=\"1.2\"/>\n";
      }
    }
  }
  // legend along the bottom.
  double lx = left;
  for (const BarSeries& s : c.series) {
    body += "<rect x=\"" + num(lx) + "\" y=\"" + num(y0 + h - 24) + "\" width=\"12\" height=\"12\" fill=\"" +
            xml_escape(s.color) + "\"/>\n";
    body += "<text x=\"" + num(lx + 16) + "\" y=\"" + num(y0 + h - 14) + "\" font-size=\"12\">" + xml_escape(s.name) +
            "</text>\n";
    lx += 24.0 + 7.5 * static_cast<double>(s.name.size()) + 12.0;
  }
}

}  // namespace

std::string render_bar_charts_svg(const std::vector<BarChart>& charts, double width_px, double height_px) {
  std::string body;
  for (std::size_t i = 0; i < charts.size(); ++i) {
    draw_chart(charts[i], width_px * static_cast<double>(i), 0.0, width_px, height_px, body);
  }
  const std::string w = num(width_px * static_cast<double>(std::max<std::size_t>(1, charts.size())));
  const std::string h = num(height_px);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w +
         "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"#ffffff\"/>\n" +
         body + "</svg>\n";
}

std::string render_bar_chart_svg(const BarChart& chart, double width_px, double height_px) {
  return render_bar_charts_svg({chart}, width_px, height_px);
}

}  // namespace mog::viz
