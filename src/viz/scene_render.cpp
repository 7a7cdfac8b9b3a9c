#include "mog/viz/scene_render.hpp"

#include <algorithm>
#include <cmath>

#include "mog/viz/svg.hpp"
#include "mog/model/color.hpp"

namespace mog::viz {

namespace {

// a round scale bar length: 1, 2 or 5 times a power of ten, near a fifth of the view.
double nice_length(double span_m) {
  const double target = span_m / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * p <= target) return m * p;
  }
  return p;
}

std::string length_label(double m) {
  char buf[32];
  if (m >= 1.0) {
    std::snprintf(buf, sizeof buf, "%g m", m);
  } else {
    std::snprintf(buf, sizeof buf, "%g mm", m * 1000.0);
  }
  return buf;
}

void draw_grasp(SvgDocument& svg, const GraspMark& mark, const model::Gripper& gripper) {
  const grasp::GraspGeometry g = grasp::grasp_geometry(mark.grasp, gripper);
  if (mark.style == GraspMark::Style::full) {
    // the jaws moved in by their travel; S between their inner faces.
    const double half = 0.5 * gripper.opening_m;
    const double left_face = half - mark.left_travel_m;
    const double right_face = -half + mark.right_travel_m;
    const double ht = 0.5 * gripper.plate_thickness_m;
    const double hl = 0.5 * gripper.plate_length_m;
    const grasp::Quad region = grasp::oriented_rectangle(g.center + (0.5 * (left_face + right_face)) * g.axis, g.axis,
                                                          0.5 * (left_face - right_face), hl);
    const grasp::Quad left = grasp::oriented_rectangle(g.center + (left_face + ht) * g.axis, g.axis, ht, hl);
    const grasp::Quad right = grasp::oriented_rectangle(g.center + (right_face - ht) * g.axis, g.axis, ht, hl);
    svg.polygon(region, "#38bdf8", "#0369a1", 0.25 * mark.opacity, 1.0);
    svg.polygon(left, mark.color, mark.color, 0.9 * mark.opacity, 1.0);
    svg.polygon(right, mark.color, mark.color, 0.6 * mark.opacity, 1.0);
    svg.line(g.center + right_face * g.axis, g.center + left_face * g.axis, "#0369a1", 1.0, true, mark.opacity);
    svg.circle(g.center, 2.5, "#0369a1");
    return;
  }
  if (mark.style == GraspMark::Style::spoke) {
    const double half = 0.06 * gripper.opening_m;
    svg.line(g.center - half * g.axis, g.center + half * g.axis, mark.color, 2.0, false, mark.opacity);
    return;
  }
  const double half = 0.5 * gripper.opening_m;
  const double tick = 0.5 * gripper.plate_length_m;
  const geom::Vec2 l = g.center + half * g.axis;
  const geom::Vec2 r = g.center - half * g.axis;
  svg.line(r, l, mark.color, 1.2, false, mark.opacity);
  svg.line(l - tick * g.across, l + tick * g.across, mark.color, 1.6, false, mark.opacity);
  svg.line(r - tick * g.across, r + tick * g.across, mark.color, 1.6, false, mark.opacity);
}

}  // namespace

Box fitted_view(const model::Scene& scene, std::span<const GraspMark> grasps, const RenderOptions& options) {
  Box box;
  for (const model::SceneObject& o : scene.objects()) box.add(o.footprint().vertices());
  for (const RenderOptions::Area& a : options.areas) box.add(a.ring_W);
  for (const GraspMark& m : grasps) {
    const grasp::GraspGeometry g = grasp::grasp_geometry(m.grasp, scene.gripper());
    if (m.style == GraspMark::Style::spoke) {
      box.add(g.center);
    } else {
      box.add(g.left_jaw);
      box.add(g.right_jaw);
    }
  }
  const double span = box.empty() ? 0.1 : std::max(box.xmax - box.xmin, box.ymax - box.ymin);
  box.inflate(0.08 * span + 0.005);
  if (!options.title.empty()) box.ymax += 0.06 * span;
  if (!options.legend.empty()) box.xmax += 0.35 * span;
  return box;
}

std::string render_scene_svg(const model::Scene& scene, std::span<const GraspMark> grasps,
                             const RenderOptions& options) {
  const Box box = options.view.empty() ? fitted_view(scene, grasps, options) : options.view;
  const double span = std::max(box.xmax - box.xmin, box.ymax - box.ymin) / 1.3;
  SvgDocument svg(box, options.width_px);

  for (const RenderOptions::Area& a : options.areas) {
    svg.polygon(a.ring_W, a.fill, "#9ca3af", 1.0, 1.0);
    if (!a.label.empty() && !a.ring_W.empty()) {
      Box corner;
      corner.add(a.ring_W);
      svg.text({corner.xmin + 0.1 * (corner.xmax - corner.xmin), corner.ymax - 0.04 * (corner.ymax - corner.ymin)}, a.label,
               12.0, "#4b5563");
    }
  }
  std::vector<geom::ConvexPolygon> footprints;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const model::SceneObject& o = scene.object(i);
    footprints.push_back(i < options.poses.size() ? o.shape().footprint.transformed(options.poses[i]) : o.footprint());
  }
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const bool lifted = i < options.heights_m.size() && options.heights_m[i] > 0.002;
    const bool outlined = i < options.outlines.size() && !options.outlines[i].empty();
    svg.polygon(footprints[i].vertices(), model::to_hex(scene.object(i).shape().color),
                outlined ? options.outlines[i] : (lifted ? "#111111" : "#333333"), lifted ? 0.55 : 0.85,
                outlined ? 3.0 : (lifted ? 2.5 : 1.2));
  }
  for (const GraspMark& m : grasps) draw_grasp(svg, m, scene.gripper());
  if (options.labels) {
    const double size = std::clamp(options.width_px / 60.0, 10.0, 16.0);
    for (std::size_t i = 0; i < scene.size(); ++i) {
      std::string label = scene.object(i).id();
      if (i < options.heights_m.size() && options.heights_m[i] > 0.002) {
        char rise[32];
        std::snprintf(rise, sizeof rise, " +%.0f mm", 1e3 * options.heights_m[i]);
        label += rise;
      }
      svg.text(footprints[i].centroid(), label, size);
    }
  }
  const double bar = nice_length(span);
  svg.scale_bar(bar, length_label(bar));
  if (!options.title.empty()) svg.caption(12.0, 22.0, options.title, 15.0, "#111");
  for (std::size_t i = 0; i < options.legend.size(); ++i) {
    const double y = 24.0 + 20.0 * static_cast<double>(i);
    svg.swatch(svg.width_px() - 190.0, y - 10.0, 14.0, options.legend[i].color);
    svg.caption(svg.width_px() - 170.0, y + 1.0, options.legend[i].label, 13.0, "#222");
  }
  return svg.str();
}

}  // namespace mog::viz
