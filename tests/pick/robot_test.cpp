#include "mog/pick/robot.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/model/camera.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/rng.hpp"
#include "mog/model/scene.hpp"

namespace mog::pick {
namespace {

using ::testing::HasSubstr;
using model::Transform3;
using model::Vec3;

// a UR5 base 0.35 m behind the table's -y edge, turned by `yaw`, optionally tilted.
Transform3 base_from_table(double yaw, double tilt = 0.0) {
  // X_TB: the base in the table frame, then inverted
  const double c = std::cos(yaw), s = std::sin(yaw), ct = std::cos(tilt), st = std::sin(tilt);
  // rotation Rz(yaw) * Rx(tilt)
  const Transform3 X_TB{c, -s * ct, s * st, 0.05, s, c * ct, -c * st, -0.55, 0.0, st, ct, -0.02, 0.0, 0.0, 0.0, 1.0};
  return model::inverse_rigid(X_TB);
}

Robot robot(double yaw = 0.3, double tilt = 0.0) {
  Robot r;
  r.base_from_table = base_from_table(yaw, tilt);
  r.bin_drop_T = {0.3, -0.2, 0.15};
  return r;
}

Vec3 axis(const Pose3& p, int c) {
  const Transform3 R = rotation_of(p.orientation);
  return {R[static_cast<std::size_t>(c)], R[static_cast<std::size_t>(4 + c)], R[static_cast<std::size_t>(8 + c)]};
}

TEST(Robot, GraspPoseMapsBackToTheTableGrasp) {
  model::Rng rng(5);
  for (int k = 0; k < 200; ++k) {
    const Robot r = robot(rng.uniform(-3.0, 3.0), rng.uniform(-0.05, 0.05));
    validate_robot(r, "robot.json");
    const grasp::Grasp g{rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2), rng.uniform(-3.2, 3.2)};
    const RobotGrasp rg = to_robot_frame(g, model::Gripper{}, 0.002, r);
    const grasp::Grasp back = from_robot_frame(rg.grasp_pose, r);
    EXPECT_NEAR(back.x, g.x, 1e-9);
    EXPECT_NEAR(back.y, g.y, 1e-9);
    // theta modulo pi
    const double d = std::remainder(back.theta - g.theta, std::numbers::pi);
    EXPECT_NEAR(d, 0.0, 1e-9);
  }
}

TEST(Robot, PushPosesMapBackToTheTablePush) {
  model::Rng rng(9);
  for (int k = 0; k < 200; ++k) {
    const Robot r = robot(rng.uniform(-3.0, 3.0), rng.uniform(-0.05, 0.05));
    const physics::Push p{{rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2)}, rng.uniform(-3.1, 3.1), rng.uniform(0.005, 0.2)};
    const RobotPush rp = to_robot_push(p, model::Gripper{}, 0.002, r);
    const physics::Push back = push_from_robot_frame(rp.push_start_pose, rp.push_end_pose, r);
    EXPECT_NEAR(back.start.x, p.start.x, 1e-9);
    EXPECT_NEAR(back.start.y, p.start.y, 1e-9);
    EXPECT_NEAR(model::wrap_angle(back.direction_rad - p.direction_rad), 0.0, 1e-9);
    EXPECT_NEAR(back.length_m, p.length_m, 1e-9);
    // the straight move is the push in the base frame, at one height and wrist yaw.
    EXPECT_NEAR(rp.push_move.desired_distance_m, p.length_m, 1e-12);
    const Vec3 moved{rp.push_end_pose.position.x - rp.push_start_pose.position.x,
                     rp.push_end_pose.position.y - rp.push_start_pose.position.y,
                     rp.push_end_pose.position.z - rp.push_start_pose.position.z};
    for (const auto& [got, want] : {std::pair{moved.x, rp.push_move.direction.x}, std::pair{moved.y, rp.push_move.direction.y},
                                    std::pair{moved.z, rp.push_move.direction.z}}) {
      EXPECT_NEAR(got, p.length_m * want, 1e-9);
    }
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(rp.push_end_pose.orientation[static_cast<std::size_t>(i)], rp.push_start_pose.orientation[static_cast<std::size_t>(i)], 1e-12);
    }
    EXPECT_DOUBLE_EQ(rp.push_opening_m, 0.0);
  }
}

TEST(Robot, ApproachAxisPointsDownIntoTheTableAndClosingAxisAlongTheta) {
  const Robot r = robot(0.7, 0.03);
  const grasp::Grasp g{0.1, -0.05, 0.4};
  const RobotGrasp rg = to_robot_frame(g, model::Gripper{}, 0.002, r);
  const Transform3 X_TB = model::inverse_rigid(r.base_from_table);
  const Vec3 z_T = model::rotate_vector(X_TB, axis(rg.grasp_pose, 2));
  const Vec3 y_T = model::rotate_vector(X_TB, axis(rg.grasp_pose, 1));
  EXPECT_NEAR(z_T.z, -1.0, 1e-12);
  EXPECT_NEAR(std::abs(y_T.x * std::cos(0.4) + y_T.y * std::sin(0.4)), 1.0, 1e-12);
  // the TCP at the plates' lower edge, the flange tcp_offset above it
  const Vec3 tcp_T = model::transform_point(X_TB, rg.tcp_grasp_pose.position);
  EXPECT_NEAR(tcp_T.z, 0.002, 1e-12);
  const Vec3 flange_T = model::transform_point(X_TB, rg.grasp_pose.position);
  EXPECT_NEAR(flange_T.z, 0.002 + r.tcp_offset_m, 1e-12);
  // pre-grasp and retreat straight above
  const Vec3 pre_T = model::transform_point(X_TB, rg.pre_grasp_pose.position);
  const Vec3 post_T = model::transform_point(X_TB, rg.post_grasp_retreat_pose.position);
  EXPECT_NEAR(pre_T.z - flange_T.z, r.approach_distance_m, 1e-12);
  EXPECT_NEAR(post_T.z - flange_T.z, r.lift_height_m, 1e-12);
  EXPECT_NEAR(pre_T.x, flange_T.x, 1e-12);
  EXPECT_NEAR(post_T.y, flange_T.y, 1e-12);
  EXPECT_DOUBLE_EQ(rg.pre_grasp_opening_m, 0.075);
  EXPECT_DOUBLE_EQ(rg.grasp_force_n, 100.0);
  EXPECT_EQ(rg.pre_grasp_approach.frame_id, r.tool_frame);
  EXPECT_EQ(rg.post_grasp_retreat.frame_id, r.base_frame);
  EXPECT_EQ(rg.frame_id, "base_link");
  EXPECT_DOUBLE_EQ(rg.pre_grasp_approach.direction.z, 1.0);
}

TEST(Robot, OfThetaAndThetaPlusPiTheWristYawNearestNeutralIsGiven) {
  Robot r = robot(0.0);
  for (const double neutral : {0.0, 1.0, 2.5, -2.0}) {
    r.neutral_yaw_rad = neutral;
    for (const double theta : {0.1, 1.7, -2.9, 3.0}) {
      const RobotGrasp a = to_robot_frame({0.0, 0.0, theta}, model::Gripper{}, 0.002, r);
      const RobotGrasp b = to_robot_frame({0.0, 0.0, theta + std::numbers::pi}, model::Gripper{}, 0.002, r);
      EXPECT_LE(std::abs(model::wrap_angle(a.wrist_yaw_rad - neutral)), 0.5 * std::numbers::pi + 1e-12);
      EXPECT_NEAR(a.wrist_yaw_rad, b.wrist_yaw_rad, 1e-9);
    }
  }
}

TEST(Robot, QuaternionRoundTrips) {
  model::Rng rng(9);
  for (int k = 0; k < 100; ++k) {
    std::array<double, 4> q{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& c : q) c /= n;
    if (q[3] < 0) {
      for (double& c : q) c = -c;
    }
    const auto back = quaternion_of(rotation_of(q));
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(back[i], q[i], 1e-12);
  }
}

void expect_rejected(const Robot& r, const std::string& field, const std::string& text) {
  try {
    validate_robot(r, "robot.json");
    FAIL() << "accepted a bad " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "robot.json");
    EXPECT_THAT(e.path(), HasSubstr(field));
    EXPECT_THAT(e.what(), HasSubstr(text));
  }
}

TEST(Robot, RejectsHostileRobots) {
  Robot r = robot();
  r.base_from_table[0] = 1.5;
  expect_rejected(r, "base_from_table", "rigid");
  r = robot();
  r.base_from_table[3] = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(r, "base_from_table[0][3]", "nan");
  r = robot();
  r.approach_distance_m = 0.0;
  expect_rejected(r, "approach_distance", "(0, 1]");
  r = robot();
  r.lift_height_m = std::numeric_limits<double>::infinity();
  expect_rejected(r, "lift_height", "inf");
  r = robot();
  r.bin_drop_T = {2.0, 0.0, 0.15};
  expect_rejected(r, "bin_drop", "beyond its reach");
  r = robot();
  r.bin_drop_T = {0.3, 0.0, -0.01};
  expect_rejected(r, "bin_drop[2]", "above the table");
  r = robot();
  r.neutral_yaw_rad = std::nan("");
  expect_rejected(r, "neutral_yaw", "nan");
}

}  // namespace
}  // namespace mog::pick
