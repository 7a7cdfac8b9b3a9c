#include "mog/grasp/grasp.hpp"

#include <algorithm>
#include <cmath>

namespace mog::grasp {

Quad oriented_rectangle(geom::Vec2 center, geom::Vec2 axis, double half_along, double half_across) {
  const geom::Vec2 a = half_along * axis;
  const geom::Vec2 n = half_across * geom::perp(axis);
  // (axis, perp(axis)) is right-handed, so this order is counter-clockwise.
  return {center - a - n, center + a - n, center + a + n, center - a + n};
}

double gripper_reach(const model::Gripper& g) {
  return std::hypot(0.5 * g.opening_m + g.plate_thickness_m, 0.5 * g.plate_length_m);
}

GraspGeometry grasp_geometry(const Grasp& grasp, const model::Gripper& gripper) {
  GraspGeometry g;
  g.center = {grasp.x, grasp.y};
  g.axis = geom::unit_from_angle(grasp.theta);
  g.across = geom::perp(g.axis);
  const double half_open = 0.5 * gripper.opening_m;
  const double half_thick = 0.5 * gripper.plate_thickness_m;
  const double half_len = 0.5 * gripper.plate_length_m;
  const geom::Vec2 offset = (half_open + half_thick) * g.axis;
  g.left_jaw = oriented_rectangle(g.center + offset, g.axis, half_thick, half_len);
  g.right_jaw = oriented_rectangle(g.center - offset, g.axis, half_thick, half_len);
  g.region = oriented_rectangle(g.center, g.axis, half_open, half_len);
  return g;
}

double plate_bottom_height(const model::Scene& scene, std::span<const std::size_t> objects) {
  double lowest_top = 0.002 * 4;
  for (const std::size_t i : objects) lowest_top = std::min(lowest_top, scene.object(i).shape().height_m);
  return 0.25 * lowest_top;  // 2 mm for every object of 8 mm or more
}

}  // namespace mog::grasp
