#include "mog/pick/robot.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "mog/model/input_error.hpp"
#include "mog/model/scene.hpp"

namespace mog::pick {

namespace {

using model::Transform3;
using model::Vec3;

double& at(Transform3& t, int r, int c) { return t[model::transform_index(r, c)]; }
double at(const Transform3& t, int r, int c) { return t[model::transform_index(r, c)]; }

Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// the transform with these columns (rotation) and origin.
Transform3 frame(const Vec3& x, const Vec3& y, const Vec3& z, const Vec3& o) {
  return {x.x, y.x, z.x, o.x, x.y, y.y, z.y, o.y, x.z, y.z, z.z, o.z, 0.0, 0.0, 0.0, 1.0};
}

Vec3 column(const Transform3& t, int c) { return {at(t, 0, c), at(t, 1, c), at(t, 2, c)}; }

Pose3 pose_of(const Transform3& t) { return {{at(t, 0, 3), at(t, 1, 3), at(t, 2, 3)}, quaternion_of(t)}; }

// the tool frame in the table frame with the TCP at p_T, closing axis at theta.
Transform3 tool_in_table(const Vec3& p_T, double theta) {
  const Vec3 z{0.0, 0.0, -1.0};
  const Vec3 y{std::cos(theta), std::sin(theta), 0.0};
  return frame(cross(y, z), y, z, p_T);
}

// the flange's pose in the base frame when the TCP frame is X_BP.
Pose3 flange(const Transform3& X_BP, double tcp_offset) {
  Transform3 X_BF = X_BP;
  const Vec3 back = (-tcp_offset) * column(X_BP, 2);
  at(X_BF, 0, 3) += back.x;
  at(X_BF, 1, 3) += back.y;
  at(X_BF, 2, 3) += back.z;
  return pose_of(X_BF);
}

double yaw_in_base(const Transform3& X_BP) {
  const Vec3 x = column(X_BP, 0);
  return std::atan2(x.y, x.x);
}

std::string num(double v) { return format_number(v); }

void require_range(double v, double lo, double hi, bool open_low, const std::string& source, const std::string& field,
                   const std::string& unit) {
  const bool ok = std::isfinite(v) && (open_low ? v > lo : v >= lo) && v <= hi;
  if (!ok) {
    throw InputError(source, field,
                     "must be a " + unit + " in " + (open_low ? "(" : "[") + num(lo) + ", " + num(hi) + "], got " + num(v));
  }
}

}  // namespace

void validate_robot(const Robot& r, const std::string& source) {
  model::validate_rigid(r.base_from_table, source, "base_from_table");
  require_range(r.tcp_offset_m, 0.0, 1.0, false, source, "tcp_offset", "length (m)");
  require_range(r.approach_distance_m, 0.0, 1.0, true, source, "approach_distance", "length (m)");
  require_range(r.lift_height_m, 0.0, 1.0, true, source, "lift_height", "length (m)");
  require_range(r.reach_m, 0.0, 5.0, true, source, "reach", "length (m)");
  if (!std::isfinite(r.neutral_yaw_rad) || std::abs(r.neutral_yaw_rad) > 2.0 * std::numbers::pi) {
    throw InputError(source, "neutral_yaw", "must be an angle in [-2 pi, 2 pi] rad, got " + num(r.neutral_yaw_rad));
  }
  const Vec3& b = r.bin_drop_T;
  for (const auto& [v, i] : {std::pair{b.x, 0}, std::pair{b.y, 1}, std::pair{b.z, 2}}) {
    if (!std::isfinite(v) || std::abs(v) > 100.0) {
      throw InputError(source, "bin_drop[" + std::to_string(i) + "]", "must be finite (within 100 m), got " + num(v));
    }
  }
  if (b.z <= 0.0) throw InputError(source, "bin_drop[2]", "the drop point must lie above the table (z > 0), got " + num(b.z));
  const Vec3 d = model::transform_point(r.base_from_table, b);
  const double dist = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (dist > r.reach_m) {
    throw InputError(source, "bin_drop",
                     "lies " + num(dist) + " m from the robot's base, beyond its reach of " + num(r.reach_m) + " m");
  }
  for (const auto& [name, field] : {std::pair{&r.base_frame, "base_frame"}, std::pair{&r.tool_frame, "tool_frame"}}) {
    const bool ok = !name->empty() && name->size() <= 256 && std::all_of(name->begin(), name->end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '/' || c == '-';
    });
    if (!ok) {
      throw InputError(source, field, "must be a frame name of letters, digits, '_', '/' and '-', got \"" + *name + "\"");
    }
  }
}

RobotGrasp to_robot_frame(const grasp::Grasp& g_T, const model::Gripper& gripper, double plate_bottom_m,
                          const Robot& robot) {
  RobotGrasp out;
  const Vec3 p_T{g_T.x, g_T.y, plate_bottom_m};
  // of theta and theta + pi, the one whose wrist yaw is nearer the neutral yaw.
  double theta = g_T.theta;
  Transform3 X_BP = model::compose(robot.base_from_table, tool_in_table(p_T, theta));
  if (std::abs(model::wrap_angle(yaw_in_base(X_BP) - robot.neutral_yaw_rad)) > 0.5 * std::numbers::pi) {
    theta = model::wrap_angle(theta + std::numbers::pi);
    X_BP = model::compose(robot.base_from_table, tool_in_table(p_T, theta));
  }
  out.grasp_T = {g_T.x, g_T.y, model::wrap_angle(theta)};
  out.wrist_yaw_rad = yaw_in_base(X_BP);
  out.tcp_grasp_pose = pose_of(X_BP);
  out.grasp_pose = flange(X_BP, robot.tcp_offset_m);
  const Vec3 up_B = model::rotate_vector(robot.base_from_table, {0.0, 0.0, 1.0});
  const auto raised = [&](double h) {
    Transform3 X = X_BP;
    at(X, 0, 3) += h * up_B.x;
    at(X, 1, 3) += h * up_B.y;
    at(X, 2, 3) += h * up_B.z;
    return flange(X, robot.tcp_offset_m);
  };
  out.pre_grasp_pose = raised(robot.approach_distance_m);
  out.post_grasp_retreat_pose = raised(robot.lift_height_m);
  // the drop: tool down, at the neutral yaw of the base frame.
  const Vec3 drop_B = model::transform_point(robot.base_from_table, robot.bin_drop_T);
  const Vec3 z_B = (-1.0) * up_B;
  Vec3 x_B{std::cos(robot.neutral_yaw_rad), std::sin(robot.neutral_yaw_rad), 0.0};
  // x in the plane normal to z (the table may be tilted in the base frame)
  const double dot = x_B.x * z_B.x + x_B.y * z_B.y + x_B.z * z_B.z;
  x_B = x_B + (-dot) * z_B;
  const double n = std::sqrt(x_B.x * x_B.x + x_B.y * x_B.y + x_B.z * x_B.z);
  x_B = (1.0 / n) * x_B;
  out.drop_pose = flange(frame(x_B, cross(z_B, x_B), z_B, drop_B), robot.tcp_offset_m);
  out.frame_id = robot.base_frame;
  out.pre_grasp_approach = {robot.tool_frame, {0.0, 0.0, 1.0}, robot.approach_distance_m, 0.5 * robot.approach_distance_m};
  out.post_grasp_retreat = {robot.base_frame, up_B, robot.lift_height_m, 0.5 * robot.lift_height_m};
  out.pre_grasp_opening_m = gripper.opening_m;
  out.grasp_opening_m = 0.0;
  out.grasp_force_n = gripper.force_n;
  return out;
}

RobotPush to_robot_push(const physics::Push& p_T, const model::Gripper& gripper, double plate_bottom_m,
                        const Robot& robot) {
  const RobotGrasp start = to_robot_frame(physics::push_start_pose(p_T), gripper, plate_bottom_m, robot);
  const geom::Vec2 along{std::cos(p_T.direction_rad), std::sin(p_T.direction_rad)};
  const geom::Vec2 end = p_T.start + p_T.length_m * along;
  // the same closing axis (and wrist yaw) at the end as at the start.
  const RobotGrasp stop = to_robot_frame(grasp::Grasp{end.x, end.y, start.grasp_T.theta}, gripper, plate_bottom_m, robot);
  RobotPush out;
  out.frame_id = robot.base_frame;
  out.push_T = p_T;
  out.wrist_yaw_rad = start.wrist_yaw_rad;
  out.pre_push_pose = start.pre_grasp_pose;
  out.push_start_pose = start.grasp_pose;
  out.push_end_pose = stop.grasp_pose;
  out.post_push_retreat_pose = stop.post_grasp_retreat_pose;
  out.pre_push_approach = start.pre_grasp_approach;
  out.post_push_retreat = stop.post_grasp_retreat;
  const Vec3 along_B = model::rotate_vector(robot.base_from_table, {along.x, along.y, 0.0});
  out.push_move = {robot.base_frame, along_B, p_T.length_m, p_T.length_m};
  out.push_opening_m = 0.0;
  out.push_force_n = gripper.force_n;
  return out;
}

physics::Push push_from_robot_frame(const Pose3& start_B, const Pose3& end_B, const Robot& robot) {
  const grasp::Grasp a = from_robot_frame(start_B, robot);
  const grasp::Grasp b = from_robot_frame(end_B, robot);
  return {{a.x, a.y}, std::atan2(b.y - a.y, b.x - a.x), std::hypot(b.x - a.x, b.y - a.y)};
}

grasp::Grasp from_robot_frame(const Pose3& grasp_pose_B, const Robot& robot) {
  Transform3 X_BF = rotation_of(grasp_pose_B.orientation);
  at(X_BF, 0, 3) = grasp_pose_B.position.x;
  at(X_BF, 1, 3) = grasp_pose_B.position.y;
  at(X_BF, 2, 3) = grasp_pose_B.position.z;
  const Transform3 X_TF = model::compose(model::inverse_rigid(robot.base_from_table), X_BF);
  const Vec3 tcp = column(X_TF, 3) + robot.tcp_offset_m * column(X_TF, 2);
  const Vec3 y = column(X_TF, 1);
  double theta = std::atan2(y.y, y.x);
  if (theta < 0.0) theta += std::numbers::pi;
  if (theta >= std::numbers::pi) theta -= std::numbers::pi;
  return {tcp.x, tcp.y, theta};
}

model::Vec3 tcp_position(const Pose3& flange_pose_B, const Robot& robot) {
  const Vec3 z = column(rotation_of(flange_pose_B.orientation), 2);
  return flange_pose_B.position + robot.tcp_offset_m * z;
}

Transform3 rotation_of(const std::array<double, 4>& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),     0.0,
          2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),     0.0,
          2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y), 0.0,
          0.0,                     0.0,                     0.0,                     1.0};
}

std::array<double, 4> quaternion_of(const Transform3& t) {
  // Shepperd's method: the largest of the four candidates is computed first, for accuracy.
  const double m00 = at(t, 0, 0), m11 = at(t, 1, 1), m22 = at(t, 2, 2);
  const double tr = m00 + m11 + m22;
  std::array<double, 4> q{};
  if (tr > 0.0) {
    const double s = 2.0 * std::sqrt(1.0 + tr);
    q = {(at(t, 2, 1) - at(t, 1, 2)) / s, (at(t, 0, 2) - at(t, 2, 0)) / s, (at(t, 1, 0) - at(t, 0, 1)) / s, 0.25 * s};
  } else if (m00 > m11 && m00 > m22) {
    const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);
    q = {0.25 * s, (at(t, 0, 1) + at(t, 1, 0)) / s, (at(t, 0, 2) + at(t, 2, 0)) / s, (at(t, 2, 1) - at(t, 1, 2)) / s};
  } else if (m11 > m22) {
    const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22);
    q = {(at(t, 0, 1) + at(t, 1, 0)) / s, 0.25 * s, (at(t, 1, 2) + at(t, 2, 1)) / s, (at(t, 0, 2) - at(t, 2, 0)) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11);
    q = {(at(t, 0, 2) + at(t, 2, 0)) / s, (at(t, 1, 2) + at(t, 2, 1)) / s, 0.25 * s, (at(t, 1, 0) - at(t, 0, 1)) / s};
  }
  if (q[3] < 0.0) {
    for (double& c : q) c = -c;
  }
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}

}  // namespace mog::pick
