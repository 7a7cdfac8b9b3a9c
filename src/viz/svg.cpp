#include "mog/viz/svg.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace mog::viz {

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

void Box::add(geom::Vec2 p) {
  xmin = std::min(xmin, p.x);
  ymin = std::min(ymin, p.y);
  xmax = std::max(xmax, p.x);
  ymax = std::max(ymax, p.y);
}

void Box::add(std::span<const geom::Vec2> points) {
  for (const geom::Vec2& p : points) add(p);
}

void Box::inflate(double margin_m) {
  xmin -= margin_m;
  ymin -= margin_m;
  xmax += margin_m;
  ymax += margin_m;
}

SvgDocument::SvgDocument(const Box& view, double width_px) : view_(view), width_px_(width_px) {
  if (view_.empty()) view_ = Box{-0.05, -0.05, 0.05, 0.05};
  const double w = std::max(view_.xmax - view_.xmin, 1e-6);
  const double h = std::max(view_.ymax - view_.ymin, 1e-6);
  scale_ = width_px_ / w;
  height_px_ = h * scale_;
}

double SvgDocument::px(double x_m) const { return (x_m - view_.xmin) * scale_; }
double SvgDocument::py(double y_m) const { return (view_.ymax - y_m) * scale_; }

void SvgDocument::polygon(std::span<const geom::Vec2> ring_W, std::string_view fill, std::string_view stroke,
                          double fill_opacity, double stroke_px) {
  if (ring_W.empty()) return;
  std::string pts;
  for (const geom::Vec2& p : ring_W) pts += fmt(px(p.x)) + "," + fmt(py(p.y)) + " ";
  pts.pop_back();
  body_ += "<polygon points=\"" + pts + "\" fill=\"" + xml_escape(fill) + "\" fill-opacity=\"" + fmt(fill_opacity) +
           "\" stroke=\"" + xml_escape(stroke) + "\" stroke-width=\"" + fmt(stroke_px) + "\" stroke-linejoin=\"round\"/>\n";
}

void SvgDocument::line(geom::Vec2 a, geom::Vec2 b, std::string_view stroke, double width, bool dashed, double opacity) {
  body_ += "<line x1=\"" + fmt(px(a.x)) + "\" y1=\"" + fmt(py(a.y)) + "\" x2=\"" + fmt(px(b.x)) + "\" y2=\"" +
           fmt(py(b.y)) + "\" stroke=\"" + xml_escape(stroke) + "\" stroke-width=\"" + fmt(width) +
           "\" stroke-opacity=\"" + fmt(opacity) + "\" stroke-linecap=\"round\"" +
           (dashed ? " stroke-dasharray=\"4 3\"" : "") + "/>\n";
}

void SvgDocument::circle(geom::Vec2 c, double radius_px, std::string_view fill) {
  body_ += "<circle cx=\"" + fmt(px(c.x)) + "\" cy=\"" + fmt(py(c.y)) + "\" r=\"" + fmt(radius_px) + "\" fill=\"" +
           xml_escape(fill) + "\"/>\n";
}

void SvgDocument::text(geom::Vec2 at, std::string_view s, double size_px, std::string_view color) {
  body_ += "<text x=\"" + fmt(px(at.x)) + "\" y=\"" + fmt(py(at.y)) + "\" font-size=\"" + fmt(size_px) +
           "\" text-anchor=\"middle\" dominant-baseline=\"central\" fill=\"" + xml_escape(color) +
           "\" stroke=\"#ffffff\" stroke-width=\"3\" stroke-opacity=\"0.8\" paint-order=\"stroke\">" + xml_escape(s) +
           "</text>\n";
}

void SvgDocument::caption(double x_px, double y_px, std::string_view s, double size_px, std::string_view color) {
  body_ += "<text x=\"" + fmt(x_px) + "\" y=\"" + fmt(y_px) + "\" font-size=\"" + fmt(size_px) + "\" fill=\"" +
           xml_escape(color) + "\">" + xml_escape(s) + "</text>\n";
}

void SvgDocument::swatch(double x_px, double y_px, double size_px, std::string_view fill) {
  body_ += "<rect x=\"" + fmt(x_px) + "\" y=\"" + fmt(y_px) + "\" width=\"" + fmt(size_px) + "\" height=\"" +
           fmt(size_px) + "\" fill=\"" + xml_escape(fill) + "\"/>\n";
}

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  b64.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      v = (v << 8) | (k < n ? static_cast<std::uint8_t>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) b64 += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63u] : '=';
  }
  return b64;
}

void SvgDocument::image(double x_px, double y_px, double width_px, double height_px, std::string_view png) {
  const std::string b64 = base64(png);
  body_ += "<image x=\"" + fmt(x_px) + "\" y=\"" + fmt(y_px) + "\" width=\"" + fmt(width_px) + "\" height=\"" +
           fmt(height_px) + "\" href=\"data:image/png;base64," + b64 + "\"/>\n";
}

void SvgDocument::outline_px(std::span<const geom::Vec2> ring_px, std::string_view stroke, double stroke_px, bool dashed) {
  std::string pts;
  for (const geom::Vec2& p : ring_px) pts += fmt(p.x) + "," + fmt(p.y) + " ";
  body_ += "<polygon points=\"" + pts + "\" fill=\"none\" stroke=\"" + xml_escape(stroke) + "\" stroke-width=\"" +
           fmt(stroke_px) + "\"" + (dashed ? " stroke-dasharray=\"4 3\"" : "") + "/>\n";
}

void SvgDocument::scale_bar(double length_m, std::string_view label) {
  const double x0 = 12.0;
  const double y0 = height_px_ - 12.0;
  const double len = length_m * scale_;
  body_ += "<line x1=\"" + fmt(x0) + "\" y1=\"" + fmt(y0) + "\" x2=\"" + fmt(x0 + len) + "\" y2=\"" + fmt(y0) +
           "\" stroke=\"#222\" stroke-width=\"3\"/>\n";
  caption(x0, y0 - 6.0, label, 11.0, "#222");
}

std::string SvgDocument::str() const {
  const std::string w = fmt(width_px_);
  const std::string h = fmt(height_px_);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w +
         "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"#fbfaf7\"/>\n" +
         body_ + "</svg>\n";
}

std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (c < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') {
          out += "\xEF\xBF\xBD";
        } else {
          out += ch;
        }
    }
  }
  return out;
}

}  // namespace mog::viz
