#pragma once
// A planned grasp in a robot's base frame: where the arm descends from, where the tool
// closes, where it retreats to and where it drops its load, with the fields of
// moveit_msgs/Grasp (docs/robot.md).
//
// Frames: T the table (z up, its top at z = 0), B the robot's base, F the flange (the
// arm's tool mounting plate, MoveIt's end-effector parent link), P the tool centre point
// (TCP): the midpoint between the fingertips, at the plates' lower edge. The tool frame's
// z axis is the approach direction (pointing down into the table), its y axis the closing
// axis, x = y cross z; F has the same axes as P, tcp_offset_m behind it along z.

#include <array>
#include <string>

#include "mog/grasp/grasp.hpp"
#include "mog/model/gripper.hpp"
#include "mog/model/transform3.hpp"
#include "mog/physics/picking_cell.hpp"

namespace mog::pick {

/// A pose: position (m) and unit quaternion (x, y, z, w), as geometry_msgs/Pose.
struct Pose3 {
  model::Vec3 position;
  std::array<double, 4> orientation{0.0, 0.0, 0.0, 1.0};  ///< x, y, z, w
};

/// The robot that executes the grasps. Every field but base_from_table has a default.
struct Robot {
  /// X_BT: the table's pose in the robot's base frame (required).
  model::Transform3 base_from_table{};
  /// Flange to TCP along the tool's z axis (m): about a Robotiq 2F-85 with its coupling
  /// on a UR5. Measure your own.
  double tcp_offset_m = 0.174;
  /// The TCP descends this far straight down onto the grasp (m), from the pre-grasp pose.
  double approach_distance_m = 0.10;
  /// The loaded TCP rises this far straight up after closing (m): the simulated cell's
  /// lift (physics::CellOptions::lift_height_m).
  double lift_height_m = 0.10;
  /// Where the TCP releases the load, in the table frame (m): above the simulated cell's
  /// bin (physics::CellLayout), 0.15 m above the table.
  model::Vec3 bin_drop_T{0.45, 0.0, 0.15};
  /// The wrist's neutral yaw (rad): the angle, in the base frame's x-y plane, of the tool's
  /// x axis that the arm prefers. Of the two equal grasps theta and theta + pi, the one
  /// whose yaw is nearer this one is given.
  double neutral_yaw_rad = 0.0;
  /// How far from the base origin the TCP can go (m): a UR5's 0.85 m.
  double reach_m = 0.85;
  /// The names of the base frame and of the flange frame, for the frame_id of the
  /// robot-frame poses and moves: a UR's "base_link" and "tool0" (whose z axis points
  /// out of the flange, as F's).
  std::string base_frame = "base_link";
  std::string tool_frame = "tool0";
};

/// Throws InputError naming `source`, the field and the value when base_from_table is not
/// a rigid transform, a distance is not finite or out of range (tcp offset [0, 1] m,
/// approach and lift (0, 1] m, reach (0, 5] m), the yaw is not finite, the bin's drop
/// point lies below the table or beyond the reach, or a frame name is empty or holds
/// other than letters, digits, '_', '/' and '-'.
void validate_robot(const Robot& robot, const std::string& source);

/// A straight move of the gripper, as moveit_msgs/GripperTranslation: a unit direction
/// in a named frame and a distance (m).
struct GripperTranslation {
  std::string frame_id;      ///< Robot::tool_frame (axes of the TCP and the flange) or Robot::base_frame
  model::Vec3 direction;     ///< unit vector
  double desired_distance_m = 0.0;
  double min_distance_m = 0.0;
};

/// A grasp as the robot executes it. Poses are the flange's (MoveIt's grasp_pose is the
/// pose of the end effector's parent link) in the base frame; `tcp` the TCP's.
struct RobotGrasp {
  std::string frame_id;               ///< the base frame's name (Robot::base_frame), of every pose
  grasp::Grasp grasp_T;               ///< the table-frame grasp, theta chosen by the neutral yaw
  double wrist_yaw_rad = 0.0;         ///< the tool x axis' angle in the base frame
  Pose3 pre_grasp_pose;               ///< above the grasp by the approach distance
  Pose3 grasp_pose;                   ///< where the jaws close
  Pose3 post_grasp_retreat_pose;      ///< above the grasp by the lift height
  Pose3 drop_pose;                    ///< above the bin, at the neutral yaw
  Pose3 tcp_grasp_pose;               ///< the TCP at grasp_pose
  GripperTranslation pre_grasp_approach;   ///< along the tool's +z (down), approach distance
  GripperTranslation post_grasp_retreat;   ///< along the table's up in the base frame, lift height
  double pre_grasp_opening_m = 0.0;   ///< between the inner plate faces before closing
  double grasp_opening_m = 0.0;       ///< commanded closed width: 0, the force stops the jaws
  double grasp_force_n = 0.0;         ///< per plate
};

/// The robot-frame grasp of the table-frame grasp `g_T` for `gripper` with the plates'
/// lower face `plate_bottom_m` above the table (grasp::plate_bottom_height). The robot
/// must be valid (validate_robot).
RobotGrasp to_robot_frame(const grasp::Grasp& g_T, const model::Gripper& gripper, double plate_bottom_m,
                          const Robot& robot);

/// A push as the robot executes it (poses of the flange in the base frame): down with the
/// jaws closed from pre_push_pose to push_start_pose, the straight move push_move to
/// push_end_pose, up to post_push_retreat_pose.
struct RobotPush {
  std::string frame_id;            ///< the base frame's name, of every pose
  physics::Push push_T;            ///< the table-frame push
  double wrist_yaw_rad = 0.0;      ///< the tool x axis' angle in the base frame, as for a grasp
  Pose3 pre_push_pose;             ///< above the start by the approach distance
  Pose3 push_start_pose;           ///< where the closed jaws come down
  Pose3 push_end_pose;             ///< where the straight move ends
  Pose3 post_push_retreat_pose;    ///< above the end by the lift height
  GripperTranslation pre_push_approach;  ///< along the tool's +z (down), approach distance
  GripperTranslation push_move;          ///< along the push in the base frame, its length
  GripperTranslation post_push_retreat;  ///< along the table's up in the base frame, lift height
  double push_opening_m = 0.0;     ///< the jaws closed
  double push_force_n = 0.0;       ///< the gripper force that keeps them closed
};

/// The robot-frame push of the table-frame push `p_T`, the plates' lower face
/// `plate_bottom_m` above the table, the wrist yaw chosen as for a grasp along it.
RobotPush to_robot_push(const physics::Push& p_T, const model::Gripper& gripper, double plate_bottom_m,
                        const Robot& robot);
/// The table-frame push from its start and end poses (flange, base frame): from the TCP
/// at the start to the TCP at the end.
physics::Push push_from_robot_frame(const Pose3& start_B, const Pose3& end_B, const Robot& robot);

/// The table-frame grasp whose grasp_pose (flange, base frame) is `grasp_pose_B`: x, y of
/// the TCP and theta of the tool's y axis, in [0, pi) (a grasp at theta equals one at
/// theta + pi).
grasp::Grasp from_robot_frame(const Pose3& grasp_pose_B, const Robot& robot);

/// The TCP's position (base frame, m) when the flange is at `flange_pose_B`: tcp_offset
/// along the flange's z axis.
model::Vec3 tcp_position(const Pose3& flange_pose_B, const Robot& robot);

/// The rotation of a unit quaternion (x, y, z, w) as a transform without translation, and
/// the quaternion (w >= 0) of a transform's rotation.
model::Transform3 rotation_of(const std::array<double, 4>& q_xyzw);
std::array<double, 4> quaternion_of(const model::Transform3& t);

}  // namespace mog::pick
