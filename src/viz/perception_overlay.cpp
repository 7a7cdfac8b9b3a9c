#include "mog/viz/perception_overlay.hpp"

#include <stdexcept>

#include "mog/perception/overlay.hpp"
#include "mog/perception/png_codec.hpp"
#include "mog/viz/svg.hpp"

namespace mog::viz {

std::string perception_overlay_svg(const model::RgbdFrame& frame, const perception::Perception& perception,
                                   const model::Scene* reference, int scale) {
  if (!frame.consistent()) throw std::invalid_argument("perception_overlay_svg: the frame's images disagree with its camera");
  if (scale < 1 || scale > 8) throw std::invalid_argument("perception_overlay_svg: scale must be 1..8");
  const double w = frame.camera.width * scale;
  const double h = frame.camera.height * scale;
  SvgDocument svg(Box{0.0, -h, w, 0.0}, w);
  svg.image(0.0, 0.0, w, h, perception::encode_color_png(frame.camera.width, frame.camera.height, frame.color));
  const std::vector<perception::OverlayOutline> outlines = perception::overlay_outlines(frame.camera, perception, reference);
  // image pixel (u, v), centres at integers, to the page's
  auto page = [&](const std::array<double, 2>& uv) { return geom::Vec2{(uv[0] + 0.5) * scale, (uv[1] + 0.5) * scale}; };
  for (const perception::OverlayOutline& o : outlines) {
    std::vector<geom::Vec2> ring;
    for (const auto& uv : o.pixels) ring.push_back(page(uv));
    switch (o.kind) {
      case perception::OverlayOutline::Kind::reference: svg.outline_px(ring, "#ffffff", 1.0, true); break;
      case perception::OverlayOutline::Kind::bottom: svg.outline_px(ring, "#000000", 1.0); break;
      case perception::OverlayOutline::Kind::top: svg.outline_px(ring, "#ffd400", 1.5); break;
    }
  }
  for (const perception::OverlayOutline& o : outlines) {
    if (o.kind != perception::OverlayOutline::Kind::top) continue;
    const geom::Vec2 c = page(o.label);
    // text() takes world coordinates: the page's y is the world's -y here
    svg.text({c.x, -c.y}, o.id, 5.0 * scale, "#111");
  }
  return svg.str();
}

}  // namespace mog::viz
