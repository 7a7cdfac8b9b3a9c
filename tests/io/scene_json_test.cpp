#include "mog/io/scene_json.hpp"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;

const model::ObjectLibrary& lib() { return builtin_library(); }

std::string one_object(const std::string& fields) { return R"({"objects": [{)" + fields + "}]}"; }

TEST(SceneJson, ParsesTheIssueExample) {
  const std::string text = R"({"objects": [
     {"id": "a", "shape": "red_triangle", "pose": [0.01, -0.02, 0.3]},
     {"id": "b", "vertices": [[-0.01,-0.01],[0.01,-0.01],[0.0,0.012]], "height": 0.03, "pose": [0.05, 0.0, 0.0]}],
    "gripper": {"preset": "robotiq-2f85", "force": 80}})";
  const model::Scene s = parse_scene(text, "example.json", lib());
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.object(0).id(), "a");
  EXPECT_EQ(s.object(0).shape().name, "red_triangle");
  EXPECT_DOUBLE_EQ(s.object(0).pose().theta, 0.3);
  EXPECT_TRUE(s.object(1).shape().name.empty());
  EXPECT_DOUBLE_EQ(s.object(1).shape().height_m, 0.03);
  EXPECT_NEAR(s.object(1).shape().footprint.area(), 0.5 * 0.02 * 0.022, 1e-15);
  EXPECT_DOUBLE_EQ(s.gripper().force_n, 80.0);
  EXPECT_DOUBLE_EQ(s.gripper().opening_m, 0.075);
  EXPECT_DOUBLE_EQ(s.gripper().plate_thickness_m, 0.010);
  EXPECT_DOUBLE_EQ(s.gripper().plate_length_m, 0.020);
  EXPECT_DOUBLE_EQ(s.gripper().plate_height_m, 0.030);
}

TEST(SceneJson, NormalisedSceneIsValidAndStable) {
  const std::string text = R"({"objects": [
     {"id": "a", "shape": "red_triangle", "pose": [0.01, -0.02, 7.0]},
     {"id": "b", "vertices": [[0.01,-0.01],[-0.01,-0.01],[0.0,0.012]], "height": 0.03, "color": "#123456",
      "pose": [0.05, 0.0, 0.0]}]})";
  const model::Scene s = parse_scene(text, "x.json", lib());
  const Json norm = scene_to_json(s);
  EXPECT_NEAR(norm["objects"][0]["pose"][2].get<double>(), 7.0 - 2 * 3.141592653589793, 1e-12);
  EXPECT_EQ(norm["objects"][1]["color"], "#123456");
  EXPECT_EQ(norm["gripper"]["preset"], "robotiq-2f85");
  const model::Scene again = parse_scene(norm.dump(), "norm.json", lib());
  EXPECT_EQ(scene_to_json(again), norm);
}

TEST(SceneJson, ObservationDataRoundTrips) {
  const std::string text = R"({"objects": [
     {"id": "a", "shape": "r_1", "pose": [0.01, -0.02, 0.3], "pose_sigma": [0.0008, 0.012], "confidence": 0.93},
     {"id": "b", "shape": "r_2", "pose": [0.05, 0.0, 0.0]}]})";
  const model::Scene s = parse_scene(text, "observed.json", lib());
  ASSERT_TRUE(s.object(0).pose_sigma().has_value());
  EXPECT_DOUBLE_EQ(s.object(0).pose_sigma()->xy_m, 0.0008);
  EXPECT_DOUBLE_EQ(s.object(0).pose_sigma()->theta_rad, 0.012);
  EXPECT_DOUBLE_EQ(*s.object(0).confidence(), 0.93);
  EXPECT_FALSE(s.object(1).pose_sigma().has_value());
  EXPECT_FALSE(s.object(1).confidence().has_value());
  const Json out = scene_to_json(s);
  EXPECT_EQ(out["objects"][0]["pose_sigma"], Json::array({0.0008, 0.012}));
  EXPECT_FALSE(out["objects"][1].contains("pose_sigma"));
  const model::Scene again = scene_from_json(out, "again", lib());
  EXPECT_EQ(again.object(0).pose_sigma(), s.object(0).pose_sigma());
  EXPECT_EQ(again.object(0).confidence(), s.object(0).confidence());
  // resolving an observation keeps what the observer said
  const model::SceneObject moved = s.object(0).with_pose({0.0, 0.0, 0.0});
  EXPECT_EQ(moved.pose_sigma(), s.object(0).pose_sigma());
}

TEST(SceneJson, DefaultSceneIsValid) {
  const model::Scene s = parse_scene(default_scene_text(), "<default scene>", lib());
  EXPECT_EQ(s.size(), 3u);
}

struct BadScene {
  const char* name;
  std::string text;
  std::vector<std::string> expected;  // substrings of the message
};

class SceneJsonRejects : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneJsonRejects, WithMessageNamingFilePathAndValue) {
  const BadScene& c = GetParam();
  try {
    (void)parse_scene(c.text, "bad.json", lib());
    FAIL() << "accepted: " << c.text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "bad.json");
    for (const std::string& s : c.expected) EXPECT_THAT(e.what(), HasSubstr(s));
  }
}

const std::string kPose = R"("pose": [0, 0, 0])";
const std::string kSquare = R"("vertices": [[-0.01,-0.01],[0.01,-0.01],[0.01,0.01],[-0.01,0.01]], "height": 0.02)";

INSTANTIATE_TEST_SUITE_P(
    Rules, SceneJsonRejects,
    ::testing::Values(
        BadScene{"Truncated", R"({"objects": [{"id": "a")", {"truncated JSON", "line 1"}},
        BadScene{"Syntax", "{\"objects\": [}\n]}", {"invalid JSON", "line 1, column"}},
        BadScene{"NotUtf8", "{\"objects\": [{\"id\": \"\xff\"}]}", {"not valid UTF-8", "byte 21", "column 22"}},
        BadScene{"Nested", std::string(200, '[') + std::string(200, ']'), {"nesting deeper than 64"}},
        BadScene{"Empty", "   \n", {"is empty"}},
        BadScene{"TopLevelArray", "[1, 2]", {"must be an object", "an array"}},
        BadScene{"NoObjects", R"({"gripper": {}})", {"objects: required field is missing"}},
        BadScene{"EmptyObjects", R"({"objects": []})", {"objects: is empty"}},
        BadScene{"ObjectsNotArray", R"({"objects": {"a": 1}})", {"objects: must be an array", "an object"}},
        BadScene{"MissingId", one_object(R"("shape": "r_1", )" + kPose), {"objects[0].id: required field is missing"}},
        BadScene{"IdNotString", one_object(R"("id": 7, "shape": "r_1", )" + kPose), {"objects[0].id", "a string", "got a number 7"}},
        BadScene{"EmptyId", one_object(R"("id": "", "shape": "r_1", )" + kPose), {"objects[0].id", "non-empty"}},
        BadScene{"RepeatedId",
                 R"({"objects": [{"id": "a", "shape": "r_1", "pose": [0, 0, 0]}, {"id": "a", "shape": "r_1", "pose": [0, 0.1, 0]}]})",
                 {"objects[1].id", "\"a\"", "more than one"}},
        BadScene{"MissingPose", one_object(R"("id": "a", "shape": "r_1")"), {"objects[0].pose: required field is missing"}},
        BadScene{"PoseWrongType", one_object(R"("id": "a", "shape": "r_1", "pose": "0,0,0")"), {"objects[0].pose", "must be an array", "\"0,0,0\""}},
        BadScene{"PoseTwoValues", one_object(R"("id": "a", "shape": "r_1", "pose": [0, 0])"), {"objects[0].pose", "[x, y, theta]", "[0,0]"}},
        BadScene{"PoseBool", one_object(R"("id": "a", "shape": "r_1", "pose": [0, true, 0])"), {"objects[0].pose[1]", "a boolean"}},
        BadScene{"PoseInfinite", one_object(R"("id": "a", "shape": "r_1", "pose": [1e999, 0, 0])"), {"line 1", "number overflow parsing '1e999'"}},
        BadScene{"PoseFar", one_object(R"("id": "a", "shape": "r_1", "pose": [0, 150.5, 0])"), {"objects[0].pose[1]", "100 m", "150.5"}},
        BadScene{"AngleAbsurd", one_object(R"("id": "a", "shape": "r_1", "pose": [0, 0, 1e6])"), {"objects[0].pose[2]", "rad", "1000000"}},
        BadScene{"SigmaOneValue", one_object(R"("id": "a", "shape": "r_1", "pose_sigma": [0.001], )" + kPose),
                 {"objects[0].pose_sigma", "[xy, theta]", "[0.001]"}},
        BadScene{"SigmaNegative", one_object(R"("id": "a", "shape": "r_1", "pose_sigma": [-0.001, 0.01], )" + kPose),
                 {"objects[0].pose_sigma", "position sigma", "-0.001"}},
        BadScene{"SigmaHuge", one_object(R"("id": "a", "shape": "r_1", "pose_sigma": [0.001, 3], )" + kPose),
                 {"objects[0].pose_sigma", "yaw sigma", "3"}},
        BadScene{"ConfidenceAboveOne", one_object(R"("id": "a", "shape": "r_1", "confidence": 1.5, )" + kPose),
                 {"objects[0].confidence", "[0, 1]", "1.5"}},
        BadScene{"UnknownShape", one_object(R"("id": "a", "shape": "nope", )" + kPose), {"objects[0].shape", "unknown shape \"nope\""}},
        BadScene{"ShapeAndVertices", one_object(R"("id": "a", "shape": "r_1", )" + kSquare + ", " + kPose), {"objects[0]", "both \"shape\" and \"vertices\""}},
        BadScene{"NeitherShapeNorVertices", one_object(R"("id": "a", )" + kPose), {"objects[0]", "needs a library \"shape\""}},
        BadScene{"HeightWithShape", one_object(R"("id": "a", "shape": "r_1", "height": 0.1, )" + kPose), {"objects[0].height", "library shape"}},
        BadScene{"NotConvex",
                 one_object(R"("id": "a", "vertices": [[0,0],[0.02,0],[0.02,0.02],[0.01,0.005],[0,0.02]], "height": 0.02, )" + kPose),
                 {"objects[0].vertices", "not convex", "vertex 3", "(0.01, 0.005)"}},
        BadScene{"Collinear", one_object(R"("id": "a", "vertices": [[0,0],[0.01,0.01],[0.02,0.02]], "height": 0.02, )" + kPose),
                 {"objects[0].vertices", "degenerate", "collinear"}},
        BadScene{"TooFewVertices", one_object(R"("id": "a", "vertices": [[0,0],[0.01,0.01]], "height": 0.02, )" + kPose),
                 {"objects[0].vertices", "too few vertices", "got 2"}},
        BadScene{"Tiny", one_object(R"("id": "a", "vertices": [[0,0],[0.0005,0],[0.0005,0.0005],[0,0.0005]], "height": 0.02, )" + kPose),
                 {"objects[0].vertices", "area", "below the minimum", "2.5e-07"}},
        BadScene{"Sliver", one_object(R"("id": "a", "vertices": [[0,0],[0.05,0],[0.05,0.0001],[0,0.0001]], "height": 0.02, )" + kPose),
                 {"objects[0].vertices", "sliver", "0.0001"}},
        BadScene{"VertexThreeCoords", one_object(R"("id": "a", "vertices": [[0,0,0],[1,0],[0,1]], "height": 0.02, )" + kPose),
                 {"objects[0].vertices[0]", "[x, y]", "[0,0,0]"}},
        BadScene{"VertexFar", one_object(R"("id": "a", "vertices": [[0,0],[101,0],[0,1]], "height": 0.02, )" + kPose),
                 {"objects[0].vertices[1][0]", "100 m", "101"}},
        BadScene{"ZeroHeight", one_object(R"("id": "a", "vertices": [[-0.01,-0.01],[0.01,-0.01],[0.01,0.01]], "height": 0, )" + kPose),
                 {"objects[0].height", "positive", "got 0"}},
        BadScene{"NegativeHeight", one_object(R"("id": "a", "vertices": [[-0.01,-0.01],[0.01,-0.01],[0.01,0.01]], "height": -0.5, )" + kPose),
                 {"objects[0].height", "positive", "-0.5"}},
        BadScene{"MissingHeight", one_object(R"("id": "a", "vertices": [[-0.01,-0.01],[0.01,-0.01],[0.01,0.01]], )" + kPose),
                 {"objects[0].height: required field is missing"}},
        BadScene{"UnknownColour", one_object(R"("id": "a", "color": "mauve", )" + kSquare + ", " + kPose), {"objects[0].color", "\"mauve\""}},
        BadScene{"UnknownObjectField", one_object(R"("id": "a", "shape": "r_1", "pos": [0, 0, 0])"), {"objects[0].pos", "unknown field"}},
        BadScene{"UnknownTopField", R"({"objects": [{"id": "a", "shape": "r_1", "pose": [0,0,0]}], "gripers": {}})", {"gripers", "unknown field"}},
        BadScene{"DuplicateKey", one_object(R"("id": "a", "shape": "r_1", "pose": [0,0,0], "pose": [1,0,0])"), {"duplicate key \"pose\"", "objects[0].pose"}},
        BadScene{"GripperNegativeOpening", R"({"objects": [{"id": "a", "shape": "r_1", "pose": [0,0,0]}], "gripper": {"opening": -0.1}})",
                 {"gripper.opening", "positive", "-0.1"}},
        BadScene{"GripperZeroForce", R"({"objects": [{"id": "a", "shape": "r_1", "pose": [0,0,0]}], "gripper": {"force": 0}})",
                 {"gripper.force", "positive", "got 0"}},
        BadScene{"GripperThicknessString", R"({"objects": [{"id": "a", "shape": "r_1", "pose": [0,0,0]}], "gripper": {"plate_thickness": "1cm"}})",
                 {"gripper.plate_thickness", "a number", "\"1cm\""}},
        BadScene{"GripperUnknownPreset", R"({"objects": [{"id": "a", "shape": "r_1", "pose": [0,0,0]}], "gripper": {"preset": "robotiq-3f"}})",
                 {"gripper.preset", "\"robotiq-3f\"", "robotiq-2f85"}},
        BadScene{"GripperUnknownField", R"({"objects": [{"id": "a", "shape": "r_1", "pose": [0,0,0]}], "gripper": {"stroke": 0.1}})",
                 {"gripper.stroke", "unknown field"}},
        BadScene{"Overlap",
                 R"({"objects": [{"id": "left", "shape": "small_yellow_cube", "pose": [0,0,0]}, {"id": "right", "shape": "small_yellow_cube", "pose": [0.02,0,0]}]})",
                 {"objects[1]", "\"right\" overlaps object \"left\"", "0.005"}}),
    [](const ::testing::TestParamInfo<BadScene>& p) { return std::string(p.param.name); });

TEST(SceneJson, TouchingObjectsAreAccepted) {
  const std::string text =
      R"({"objects": [{"id": "l", "shape": "small_yellow_cube", "pose": [0,0,0]}, {"id": "r", "shape": "small_yellow_cube", "pose": [0.025,0,0]}]})";
  EXPECT_EQ(parse_scene(text, "t.json", lib()).size(), 2u);
}

TEST(SceneJson, LoadSceneNamesMissingFile) {
  try {
    (void)load_scene("/nonexistent/scene.json", lib());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/scene.json");
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
}

TEST(SceneJson, SharedExampleScenesAreValid) {
  for (const char* name : {"default.json", "three_in_a_row.json", "single_cube.json"}) {
    const std::string path = std::string(MOG_SOURCE_DIR) + "/data/scenes/" + name;
    EXPECT_NO_THROW((void)load_scene(path, lib())) << path;
  }
}

}  // namespace
}  // namespace mog::io
