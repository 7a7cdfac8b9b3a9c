#pragma once
// A minimal SVG writer in world coordinates (metres, y up).

#include <span>
#include <string>
#include <string_view>

#include "mog/geom/vec2.hpp"

namespace mog::viz {

/// `bytes` in base64 (RFC 4648, padded): for data: URLs of embedded images.
std::string base64(std::string_view bytes);

/// An axis-aligned box in the world frame (m).
struct Box {
  double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
  void add(geom::Vec2 p);
  void add(std::span<const geom::Vec2> points);
  void inflate(double margin_m);
  [[nodiscard]] bool empty() const { return xmin > xmax; }
};

/// Builds one SVG picture of the world box `view`; `width_px` sets the scale. World y
/// points up on the page. Not copyable state beyond its text; cheap to move.
class SvgDocument {
 public:
  SvgDocument(const Box& view, double width_px);

  void polygon(std::span<const geom::Vec2> ring_W, std::string_view fill, std::string_view stroke,
               double fill_opacity = 1.0, double stroke_px = 1.0);
  void line(geom::Vec2 a_W, geom::Vec2 b_W, std::string_view stroke, double width_px, bool dashed = false,
            double opacity = 1.0);
  void circle(geom::Vec2 c_W, double radius_px, std::string_view fill);
  /// Text centred on `at_W` (haloed so it reads on any fill).
  void text(geom::Vec2 at_W, std::string_view s, double size_px, std::string_view color = "#111");
  /// Text at pixel coordinates (for captions), left-aligned.
  void caption(double x_px, double y_px, std::string_view s, double size_px, std::string_view color = "#333");
  /// A filled square at pixel coordinates (legends).
  void swatch(double x_px, double y_px, double size_px, std::string_view fill);
  /// An embedded PNG image (its file's bytes) covering the box at pixel coordinates.
  void image(double x_px, double y_px, double width_px, double height_px, std::string_view png);
  /// A closed outline at pixel coordinates (x right, y down).
  void outline_px(std::span<const geom::Vec2> ring_px, std::string_view stroke, double stroke_px, bool dashed = false);
  /// A scale bar of `length_m` in the lower left corner.
  void scale_bar(double length_m, std::string_view label);

  [[nodiscard]] double width_px() const { return width_px_; }
  [[nodiscard]] double height_px() const { return height_px_; }
  /// The finished document.
  [[nodiscard]] std::string str() const;

 private:
  [[nodiscard]] double px(double x_m) const;
  [[nodiscard]] double py(double y_m) const;
  Box view_;
  double scale_;  // px per m
  double width_px_;
  double height_px_;
  std::string body_;
};

/// Escapes text for XML content and attributes; control characters that XML 1.0 cannot
/// hold become U+FFFD.
std::string xml_escape(std::string_view s);

}  // namespace mog::viz
