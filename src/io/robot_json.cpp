#include "mog/io/robot_json.hpp"

#include <algorithm>

#include "mog/io/file_io.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::io {

namespace {

Json vec3_to_json(const model::Vec3& v) { return Json{{"x", v.x}, {"y", v.y}, {"z", v.z}}; }

model::Vec3 vec3_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j, {"x", "y", "z"}, path);
  return {require_number(require_field(j, "x", path), path_key(path, "x")),
          require_number(require_field(j, "y", path), path_key(path, "y")),
          require_number(require_field(j, "z", path), path_key(path, "z"))};
}

std::string frame_of(const Json& stamped, const std::string& path) {
  const Json& header = require_object(require_field(stamped, "header", path), path_key(path, "header"));
  reject_unknown_keys(header, {"frame_id"}, path_key(path, "header"));
  return require_string(require_field(header, "frame_id", path_key(path, "header")), path_key(path_key(path, "header"), "frame_id"));
}

pick::Pose3 read_pose(const Json& stamped, const std::string& path) {
  require_object(stamped, path);
  reject_unknown_keys(stamped, {"header", "pose"}, path);
  frame_of(stamped, path);
  const std::string at = path_key(path, "pose");
  const Json& pose = require_object(require_field(stamped, "pose", path), at);
  reject_unknown_keys(pose, {"position", "orientation"}, at);
  pick::Pose3 p;
  p.position = vec3_from_json(require_field(pose, "position", at), path_key(at, "position"));
  const std::string qp = path_key(at, "orientation");
  const Json& q = require_object(require_field(pose, "orientation", at), qp);
  reject_unknown_keys(q, {"x", "y", "z", "w"}, qp);
  std::size_t i = 0;
  for (const char* k : {"x", "y", "z", "w"}) p.orientation[i++] = require_number(require_field(q, k, qp), path_key(qp, k));
  return p;
}

Json translation_to_json(const pick::GripperTranslation& t) {
  return Json{{"direction", Json{{"header", Json{{"frame_id", t.frame_id}}}, {"vector", vec3_to_json(t.direction)}}},
              {"desired_distance", t.desired_distance_m},
              {"min_distance", t.min_distance_m}};
}

pick::GripperTranslation translation_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j, {"direction", "desired_distance", "min_distance"}, path);
  pick::GripperTranslation t;
  const std::string dp = path_key(path, "direction");
  const Json& d = require_object(require_field(j, "direction", path), dp);
  reject_unknown_keys(d, {"header", "vector"}, dp);
  t.frame_id = frame_of(d, dp);
  t.direction = vec3_from_json(require_field(d, "vector", dp), path_key(dp, "vector"));
  t.desired_distance_m = require_number(require_field(j, "desired_distance", path), path_key(path, "desired_distance"));
  t.min_distance_m = require_number(require_field(j, "min_distance", path), path_key(path, "min_distance"));
  return t;
}

// a posture: the width between the inner plate faces (m) and the effort (N).
Json posture_to_json(double width_m, double effort_n) { return Json{{"width", width_m}, {"effort", effort_n}}; }

std::pair<double, double> posture_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j, {"width", "effort"}, path);
  return {require_number(require_field(j, "width", path), path_key(path, "width")),
          require_number(require_field(j, "effort", path), path_key(path, "effort"))};
}

std::string robot_keys() {
  return "base_from_table, tcp_offset, approach_distance, lift_height, bin_drop, neutral_yaw, reach, base_frame, tool_frame";
}

}  // namespace

Json robot_to_json(const pick::Robot& r) {
  Json rows = Json::array();
  for (std::size_t i = 0; i < 4; ++i) {
    rows.push_back(Json::array({r.base_from_table[4 * i], r.base_from_table[4 * i + 1], r.base_from_table[4 * i + 2],
                                r.base_from_table[4 * i + 3]}));
  }
  Json j = Json::object();
  j["base_from_table"] = std::move(rows);
  j["tcp_offset"] = r.tcp_offset_m;
  j["approach_distance"] = r.approach_distance_m;
  j["lift_height"] = r.lift_height_m;
  j["bin_drop"] = Json::array({r.bin_drop_T.x, r.bin_drop_T.y, r.bin_drop_T.z});
  j["neutral_yaw"] = r.neutral_yaw_rad;
  j["reach"] = r.reach_m;
  j["base_frame"] = r.base_frame;
  j["tool_frame"] = r.tool_frame;
  return j;
}

pick::Robot robot_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  for (const auto& item : j.items()) {
    static constexpr std::string_view keys[] = {"base_from_table", "tcp_offset", "approach_distance", "lift_height", "bin_drop",
                                                "neutral_yaw",     "reach",      "base_frame",        "tool_frame"};
    if (std::find(std::begin(keys), std::end(keys), item.key()) == std::end(keys)) {
      throw InputError({}, path_key(path, item.key()), "unknown field (expected one of: " + robot_keys() + ")");
    }
  }
  pick::Robot r;
  const std::string tp = path_key(path, "base_from_table");
  const Json& rows = require_array(require_field(j, "base_from_table", path), tp);
  if (rows.size() != 4) throw InputError({}, tp, "must be 4 rows of 4 numbers (a 4x4 transform), got " + brief(rows));
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string rp = path_index(tp, i);
    const Json& row = require_array(rows[i], rp);
    if (row.size() != 4) throw InputError({}, rp, "must be a row of 4 numbers, got " + brief(row));
    for (std::size_t k = 0; k < 4; ++k) r.base_from_table[4 * i + k] = require_number(row[k], path_index(rp, k));
  }
  const auto number = [&](const char* key, double& out) {
    if (const Json* v = optional_field(j, key)) out = require_number(*v, path_key(path, key));
  };
  number("tcp_offset", r.tcp_offset_m);
  number("approach_distance", r.approach_distance_m);
  number("lift_height", r.lift_height_m);
  number("neutral_yaw", r.neutral_yaw_rad);
  number("reach", r.reach_m);
  if (const Json* v = optional_field(j, "bin_drop")) {
    const std::string bp = path_key(path, "bin_drop");
    const Json& b = require_array(*v, bp);
    if (b.size() != 3) throw InputError({}, bp, "must be a point [x, y, z] of the table frame (m), got " + brief(b));
    r.bin_drop_T = {require_number(b[0], path_index(bp, 0)), require_number(b[1], path_index(bp, 1)),
                    require_number(b[2], path_index(bp, 2))};
  }
  for (const auto& [key, out] : {std::pair{"base_frame", &r.base_frame}, std::pair{"tool_frame", &r.tool_frame}}) {
    if (const Json* v = optional_field(j, key)) *out = require_string(*v, path_key(path, key));
  }
  try {
    pick::validate_robot(r, {});
  } catch (const InputError& e) {
    // the checks name the robot's own fields; here they lie under `path`.
    throw InputError({}, path.empty() ? e.path() : path + "." + e.path(), e.message());
  }
  return r;
}

pick::Robot load_robot(const std::string& file) {
  try {
    return robot_from_json(parse_json(read_text_file(file), file));
  } catch (const InputError& e) {
    if (!e.source().empty()) throw;
    throw e.with_source(file);
  }
}

pick::Pose3 pose_stamped_from_json(const Json& j, const std::string& path) { return read_pose(j, path); }

Json pose_stamped_to_json(const pick::Pose3& p, const std::string& frame_id) {
  const auto& q = p.orientation;
  return Json{{"header", Json{{"frame_id", frame_id}}},
              {"pose", Json{{"position", vec3_to_json(p.position)},
                            {"orientation", Json{{"x", q[0]}, {"y", q[1]}, {"z", q[2]}, {"w", q[3]}}}}}};
}

void write_robot_grasp(Json& j, const pick::RobotGrasp& g, const std::vector<std::string>& group) {
  j["grasp_pose"] = pose_stamped_to_json(g.grasp_pose, g.frame_id);
  j["pre_grasp_approach"] = translation_to_json(g.pre_grasp_approach);
  j["post_grasp_retreat"] = translation_to_json(g.post_grasp_retreat);
  j["pre_grasp_posture"] = posture_to_json(g.pre_grasp_opening_m, g.grasp_force_n);
  j["grasp_posture"] = posture_to_json(g.grasp_opening_m, g.grasp_force_n);
  j["max_contact_force"] = g.grasp_force_n;
  j["allowed_touch_objects"] = group;
  j["pre_grasp_pose"] = pose_stamped_to_json(g.pre_grasp_pose, g.frame_id);
  j["post_grasp_retreat_pose"] = pose_stamped_to_json(g.post_grasp_retreat_pose, g.frame_id);
  j["drop_pose"] = pose_stamped_to_json(g.drop_pose, g.frame_id);
  j["tcp_grasp_pose"] = pose_stamped_to_json(g.tcp_grasp_pose, g.frame_id);
  j["wrist_yaw"] = g.wrist_yaw_rad;
  j["robot_grasp"] = grasp_to_json(g.grasp_T);
}

bool has_robot_grasp(const Json& j) { return j.is_object() && j.contains("grasp_pose"); }

void write_robot_push(Json& j, const pick::RobotPush& p) {
  j["pre_push_pose"] = pose_stamped_to_json(p.pre_push_pose, p.frame_id);
  j["push_start_pose"] = pose_stamped_to_json(p.push_start_pose, p.frame_id);
  j["push_end_pose"] = pose_stamped_to_json(p.push_end_pose, p.frame_id);
  j["post_push_retreat_pose"] = pose_stamped_to_json(p.post_push_retreat_pose, p.frame_id);
  j["pre_push_approach"] = translation_to_json(p.pre_push_approach);
  j["push_move"] = translation_to_json(p.push_move);
  j["post_push_retreat"] = translation_to_json(p.post_push_retreat);
  j["push_posture"] = posture_to_json(p.push_opening_m, p.push_force_n);
  j["wrist_yaw"] = p.wrist_yaw_rad;
}

bool has_robot_push(const Json& j) { return j.is_object() && j.contains("push_start_pose"); }

pick::RobotPush read_robot_push(const Json& j, const std::string& path, const physics::Push& push_T) {
  require_object(j, path);
  pick::RobotPush p;
  p.push_T = push_T;
  const auto pose = [&](const char* key) { return read_pose(require_field(j, key, path), path_key(path, key)); };
  const auto move = [&](const char* key) { return translation_from_json(require_field(j, key, path), path_key(path, key)); };
  p.frame_id = frame_of(require_field(j, "push_start_pose", path), path_key(path, "push_start_pose"));
  p.pre_push_pose = pose("pre_push_pose");
  p.push_start_pose = pose("push_start_pose");
  p.push_end_pose = pose("push_end_pose");
  p.post_push_retreat_pose = pose("post_push_retreat_pose");
  p.pre_push_approach = move("pre_push_approach");
  p.push_move = move("push_move");
  p.post_push_retreat = move("post_push_retreat");
  const auto [width, effort] = posture_from_json(require_field(j, "push_posture", path), path_key(path, "push_posture"));
  p.push_opening_m = width;
  p.push_force_n = effort;
  p.wrist_yaw_rad = require_number(require_field(j, "wrist_yaw", path), path_key(path, "wrist_yaw"));
  return p;
}

pick::RobotGrasp read_robot_grasp(const Json& j, const std::string& path) {
  require_object(j, path);
  pick::RobotGrasp g;
  const auto pose = [&](const char* key) { return read_pose(require_field(j, key, path), path_key(path, key)); };
  g.grasp_pose = pose("grasp_pose");
  g.frame_id = frame_of(require_field(j, "grasp_pose", path), path_key(path, "grasp_pose"));
  g.pre_grasp_pose = pose("pre_grasp_pose");
  g.post_grasp_retreat_pose = pose("post_grasp_retreat_pose");
  g.drop_pose = pose("drop_pose");
  g.tcp_grasp_pose = pose("tcp_grasp_pose");
  g.pre_grasp_approach = translation_from_json(require_field(j, "pre_grasp_approach", path), path_key(path, "pre_grasp_approach"));
  g.post_grasp_retreat = translation_from_json(require_field(j, "post_grasp_retreat", path), path_key(path, "post_grasp_retreat"));
  g.pre_grasp_opening_m = posture_from_json(require_field(j, "pre_grasp_posture", path), path_key(path, "pre_grasp_posture")).first;
  const auto [width, effort] = posture_from_json(require_field(j, "grasp_posture", path), path_key(path, "grasp_posture"));
  g.grasp_opening_m = width;
  g.grasp_force_n = effort;
  g.wrist_yaw_rad = require_number(require_field(j, "wrist_yaw", path), path_key(path, "wrist_yaw"));
  const std::string gp = path_key(path, "robot_grasp");
  const Json& a = require_array(require_field(j, "robot_grasp", path), gp);
  if (a.size() != 3) throw InputError({}, gp, "must be [x, y, theta] (m, m, rad), got " + brief(a));
  g.grasp_T = {require_number(a[0], path_index(gp, 0)), require_number(a[1], path_index(gp, 1)),
               require_number(a[2], path_index(gp, 2))};
  return g;
}

}  // namespace mog::io
