#pragma once
// The robot block and robot-frame grasps as JSON (docs/robot.md).
//
//   {"base_from_table": [[1, 0, 0, 0.0], [0, 1, 0, 0.55], [0, 0, 1, 0.02], [0, 0, 0, 1]],
//    "tcp_offset": 0.174, "approach_distance": 0.1, "lift_height": 0.1,
//    "bin_drop": [0.45, 0.0, 0.15], "neutral_yaw": 0.0, "reach": 0.85,
//    "base_frame": "base_link", "tool_frame": "tool0"}
//
// base_from_table is X_BT, the table's pose in the robot's base frame, row-major (m);
// bin_drop is a point of the table frame (m); neutral_yaw is in rad. Only
// base_from_table is required; the others default as pick::Robot says.
//
// A robot-frame grasp is written with the field names of moveit_msgs/Grasp: grasp_pose
// (a geometry_msgs/PoseStamped), pre_grasp_approach and post_grasp_retreat
// (moveit_msgs/GripperTranslation), pre_grasp_posture and grasp_posture (the jaws' width
// and effort), max_contact_force, allowed_touch_objects, plus pre_grasp_pose,
// post_grasp_retreat_pose, drop_pose and tcp_grasp_pose (PoseStamped), wrist_yaw (rad)
// and robot_grasp ([x, y, theta] in the table frame, theta as the robot turns).

#include <string>
#include <vector>

#include "mog/io/json_read.hpp"
#include "mog/pick/robot.hpp"

namespace mog::io {

/// Every field of the robot block.
Json robot_to_json(const pick::Robot& robot);

/// The robot block at `path` (the document itself when empty), validated
/// (pick::validate_robot): unknown fields, a transform that is not rigid, a NaN, a drop
/// point beyond the reach are InputError naming the field under `path`, without a source.
pick::Robot robot_from_json(const Json& j, const std::string& path = {});

/// read_text_file + parse_json + robot_from_json, errors naming the file.
pick::Robot load_robot(const std::string& file);

/// geometry_msgs/PoseStamped: {"header": {"frame_id"}, "pose": {"position": {x, y, z},
/// "orientation": {x, y, z, w}}}.
Json pose_stamped_to_json(const pick::Pose3& pose, const std::string& frame_id);
/// The pose of a PoseStamped at `path` (its frame_id is not checked). Throws InputError.
pick::Pose3 pose_stamped_from_json(const Json& j, const std::string& path);

/// Writes the moveit_msgs/Grasp fields of `g` (and the other robot-frame fields above)
/// into the object `j`; allowed_touch_objects is `group`.
void write_robot_grasp(Json& j, const pick::RobotGrasp& g, const std::vector<std::string>& group);

/// The robot-frame grasp whose fields write_robot_grasp wrote into the object `j` at
/// `path`. Throws InputError (no source) naming the field.
pick::RobotGrasp read_robot_grasp(const Json& j, const std::string& path);

/// Whether the object `j` holds robot-frame grasp fields (its grasp_pose).
bool has_robot_grasp(const Json& j);

/// Writes a robot-frame push's fields into the object `j`: push_start_pose, push_end_pose,
/// pre_push_pose, post_push_retreat_pose (PoseStamped), pre_push_approach, push_move,
/// post_push_retreat (GripperTranslation), push_posture (closed), wrist_yaw.
void write_robot_push(Json& j, const pick::RobotPush& p);
/// The robot-frame push whose fields write_robot_push wrote into `j` at `path`, its
/// table-frame push `push_T`. Throws InputError (no source) naming the field.
pick::RobotPush read_robot_push(const Json& j, const std::string& path, const physics::Push& push_T);
/// Whether the object `j` holds robot-frame push fields (its push_start_pose).
bool has_robot_push(const Json& j);

}  // namespace mog::io
