// The robot block: defaults, a round trip, and hostile blocks refused with the field
// named; robot-frame grasps under moveit_msgs/Grasp's names, read back exactly.

#include "mog/io/robot_json.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/model/input_error.hpp"
#include "temp_folder.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;

// a base 0.55 m behind the table's -y edge, its x axis along the table's y.
Json block() {
  return parse_json(R"({"base_from_table": [[0, -1, 0, -0.55], [1, 0, 0, 0], [0, 0, 1, 0.02], [0, 0, 0, 1]]})", "robot.json");
}

TEST(RobotJson, OnlyTheTransformIsRequiredAndTheRestDefaults) {
  const pick::Robot r = robot_from_json(block());
  const pick::Robot d;
  EXPECT_DOUBLE_EQ(r.base_from_table[1], -1.0);
  EXPECT_DOUBLE_EQ(r.base_from_table[3], -0.55);
  EXPECT_EQ(r.tcp_offset_m, d.tcp_offset_m);
  EXPECT_EQ(r.approach_distance_m, d.approach_distance_m);
  EXPECT_EQ(r.lift_height_m, d.lift_height_m);
  EXPECT_EQ(r.bin_drop_T, d.bin_drop_T);
  EXPECT_EQ(r.neutral_yaw_rad, d.neutral_yaw_rad);
  EXPECT_EQ(r.base_frame, "base_link");
  EXPECT_EQ(r.tool_frame, "tool0");
}

TEST(RobotJson, RoundTrips) {
  Json j = block();
  j["tcp_offset"] = 0.2;
  j["bin_drop"] = Json::array({0.4, 0.05, 0.2});
  j["neutral_yaw"] = 1.2;
  j["base_frame"] = "ur5/base_link";
  const pick::Robot r = robot_from_json(j);
  const Json out = robot_to_json(r);
  EXPECT_EQ(robot_to_json(robot_from_json(out)), out);
  EXPECT_DOUBLE_EQ(robot_from_json(out).bin_drop_T.y, 0.05);
}

void expect_refused(const Json& j, const std::string& path, const std::string& text) {
  try {
    robot_from_json(j, "robot");
    FAIL() << "accepted " << j.dump();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(text));
  }
}

TEST(RobotJson, HostileBlocksNameTheField) {
  Json j = block();
  j["base_from_table"][0][0] = 2.0;  // a scaled axis: not rigid
  expect_refused(j, "robot.base_from_table", "rigid");
  j = block();
  j["base_from_table"][1][3] = "NaN";
  expect_refused(j, "robot.base_from_table[1][3]", "number");
  j = block();
  j["bin_drop"] = Json::array({0.45, 3.0, 0.15});  // off the robot's reachable side
  expect_refused(j, "robot.bin_drop", "beyond its reach");
  j = block();
  j["bin_drop"] = Json::array({0.45, 0.0});
  expect_refused(j, "robot.bin_drop", "[x, y, z]");
  j = block();
  j["lift_height"] = -0.1;
  expect_refused(j, "robot.lift_height", "(0, 1]");
  j = block();
  j["approach"] = 0.1;
  expect_refused(j, "robot.approach", "unknown field");
  j = block();
  j["tool_frame"] = "tool 0";
  expect_refused(j, "robot.tool_frame", "frame name");
  expect_refused(parse_json(R"({"tcp_offset": 0.1})", "r"), "robot.base_from_table", "missing");
}

class RobotFile : public test::TempFolderTest {};

TEST_F(RobotFile, ErrorsNameTheFile) {
  const std::string f = file("robot.json", R"({"base_from_table": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]})");
  try {
    load_robot(f);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), f);
    EXPECT_EQ(e.path(), "base_from_table");
    EXPECT_THAT(e.what(), HasSubstr("4 rows"));
  }
}

TEST(RobotJson, ARobotFrameGraspReadsBackExactly) {
  const pick::Robot r = robot_from_json(block());
  const pick::RobotGrasp g = pick::to_robot_frame({0.031, -0.0127, 2.6}, model::Gripper{}, 0.002, r);
  Json j = Json::object();
  write_robot_grasp(j, g, {"a", "b"});
  EXPECT_EQ(j["grasp_pose"]["header"]["frame_id"], "base_link");
  EXPECT_EQ(j["pre_grasp_approach"]["direction"]["header"]["frame_id"], "tool0");
  EXPECT_EQ(j["allowed_touch_objects"], Json::array({"a", "b"}));
  EXPECT_DOUBLE_EQ(j["pre_grasp_posture"]["width"].get<double>(), 0.075);
  EXPECT_DOUBLE_EQ(j["max_contact_force"].get<double>(), 100.0);
  // through text, as a robot node would get it
  const Json back = parse_json(j.dump(), "step");
  const pick::RobotGrasp h = read_robot_grasp(back, "");
  Json again = Json::object();
  write_robot_grasp(again, h, {"a", "b"});
  EXPECT_EQ(again, j);
  EXPECT_EQ(h.grasp_pose.orientation, g.grasp_pose.orientation);
  EXPECT_EQ(h.drop_pose.position, g.drop_pose.position);
  Json bad = j;
  bad["grasp_pose"]["pose"]["orientation"].erase("w");
  EXPECT_THROW(read_robot_grasp(bad, "step"), InputError);
}

}  // namespace
}  // namespace mog::io
