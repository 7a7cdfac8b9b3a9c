#pragma once
// A parallel-jaw grasp in the plane and its geometry.

#include <array>
#include <span>

#include "mog/geom/vec2.hpp"
#include "mog/model/gripper.hpp"
#include "mog/model/scene.hpp"

namespace mog::grasp {

/// A grasp u = (x, y, theta) in the world frame: (x, y) is the midpoint between the jaws
/// (m) and theta the direction of the closing axis, the line through both plate centres,
/// from the world x axis (rad). The jaw on the +theta side is the left jaw.
struct Grasp {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  friend bool operator==(const Grasp&, const Grasp&) = default;
};

/// A rectangle as a counter-clockwise ring of its 4 corners (world frame).
using Quad = std::array<geom::Vec2, 4>;

/// The open gripper at a grasp, in the world frame.
struct GraspGeometry {
  geom::Vec2 center;  ///< midpoint between the jaws
  geom::Vec2 axis;    ///< unit closing axis, pointing from the right jaw to the left jaw
  geom::Vec2 across;  ///< unit vector across the jaws: axis rotated by +90 degrees
  Quad left_jaw;      ///< plate_thickness along the axis x plate_length across it
  Quad right_jaw;
  Quad region;        ///< the internal region S: opening x plate_length between inner faces
};

/// Jaw rectangles centred at opening/2 + plate_thickness/2 on each side of the centre
/// along the closing axis, and S between their inner faces.
GraspGeometry grasp_geometry(const Grasp& grasp, const model::Gripper& gripper);

/// Distance (m) from a grasp's centre to the farthest corner of its open jaws.
double gripper_reach(const model::Gripper& gripper);

/// A rectangle centred at `center` with half sizes `half_along` (along `axis`) and
/// `half_across`, counter-clockwise.
Quad oriented_rectangle(geom::Vec2 center, geom::Vec2 axis, double half_along, double half_across);

/// Height of the plates' lower face above the table (m) when grasping `objects` (scene
/// indices): a quarter of the lowest object's height, at most 2 mm, so the plates are
/// below every object's top and clear the table. The planner's physics and the robot
/// frame (pick/robot.hpp) both use it.
double plate_bottom_height(const model::Scene& scene, std::span<const std::size_t> objects);

inline std::span<const geom::Vec2> ring(const Quad& q) { return q; }

}  // namespace mog::grasp
