// Camera files: the documented form, round trips, and hostile documents refused with the
// file and the field.

#include "mog/io/camera_json.hpp"

#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "input_error_text.hpp"
#include "mog/io/json_write.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;

constexpr const char* kGood = R"({"width": 640, "height": 480, "K": [570, 0, 319.5, 0, 570, 239.5, 0, 0, 1],
  "depth_scale": 0.001, "table_from_camera": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0.85], [0, 0, 0, 1]]})";

TEST(CameraJson, ReadsTheDocumentedForm) {
  const model::CameraModel c = parse_camera(kGood, "cam.json");
  EXPECT_EQ(c, model::overhead_camera());
  EXPECT_FALSE(c.distorted());
}

TEST(CameraJson, RoundTripsWithAndWithoutDistortion) {
  model::CameraModel c = model::tilted(model::overhead_camera(0.95, 0.05, -0.02), 0.14, 0.6);
  c.K[2] = 331.25;
  c.K[4] = 566.0;
  EXPECT_EQ(parse_camera(to_pretty_json(camera_to_json(c)), "c.json"), c);
  const Json plain = camera_to_json(c);
  EXPECT_FALSE(plain.contains("D"));
  c.D = {0.08, -0.2, 0.001, -0.0005, 0.05};
  const Json distorted = camera_to_json(c);
  ASSERT_TRUE(distorted.contains("D"));
  EXPECT_EQ(parse_camera(to_pretty_json(distorted), "c.json"), c);
  // the fields in the documented order.
  std::string keys;
  for (const auto& [k, v] : distorted.items()) keys += k + " ";
  EXPECT_EQ(keys, "width height K depth_scale table_from_camera D ");
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(CameraJson, RefusesHostileDocumentsNamingTheFileAndTheField) {
  const auto error = [](const std::string& text) { return test::input_error_of([&] { parse_camera(text, "cam.json"); }); };
  EXPECT_THAT(error(with("0, 0, 1]", "0, 0]")), HasSubstr("cam.json: K: must be 9 numbers [fx, 0, cx, 0, fy, cy, 0, 0, 1]"));
  EXPECT_THAT(error(with("[570, 0, 319.5", "[\"570\", 0, 319.5")), HasSubstr("cam.json: K[0]: "));
  EXPECT_THAT(error(with("[570, 0, 319.5", "[570, 1, 319.5")), HasSubstr("cam.json: K: must be a pinhole matrix"));
  EXPECT_THAT(error(with("[570, 0, 319.5", "[-570, 0, 319.5")), HasSubstr("cam.json: K: fx (K[0]) and fy (K[4]) must be positive"));
  EXPECT_THAT(error(with("0.85]", "1e999]")), HasSubstr("cam.json"));
  EXPECT_THAT(error(with("[0, -1, 0, 0]", "[0, -1.1, 0, 0]")),
              HasSubstr("cam.json: table_from_camera: is not a rigid transform"));
  EXPECT_THAT(error(with("[0, 0, -1, 0.85]", "[0, 0, 1, 0.85]")), HasSubstr("table_from_camera: is a reflection"));
  EXPECT_THAT(error(with("[0, 0, 0, 1]]", "[0, 0, 0.5, 1]]")), HasSubstr("table_from_camera[3][2]: the last row must be 0 0 0 1"));
  EXPECT_THAT(error(with("[0, 0, -1, 0.85]", "[0, 0, -1]")), HasSubstr("table_from_camera[2]: must be 4 numbers"));
  EXPECT_THAT(error(with(", [0, 0, 0, 1]]", "]")), HasSubstr("table_from_camera: must be 4 rows of 4 numbers"));
  EXPECT_THAT(error(with("\"depth_scale\": 0.001,", "")), HasSubstr("cam.json: depth_scale: "));
  EXPECT_THAT(error(with("\"depth_scale\": 0.001", "\"depth_scale\": 0")), HasSubstr("depth_scale: must be a positive number"));
  EXPECT_THAT(error(with("\"width\": 640", "\"width\": 64.5")), HasSubstr("cam.json: width: must be a non-negative integer"));
  EXPECT_THAT(error(with("\"width\": 640", "\"width\": 8")), HasSubstr("cam.json: width: must be 16..8192 pixels, got 8"));
  EXPECT_THAT(error(with("\"height\": 480", "\"height\": 99999999999")), HasSubstr("height: must be 16..8192 pixels"));
  EXPECT_THAT(error(with("\"width\": 640,", "")), HasSubstr("width"));
  EXPECT_THAT(error(with("\"width\": 640", "\"width\": 640, \"fov\": 1")), HasSubstr("cam.json: fov: unknown field"));
  EXPECT_THAT(error(with("\"width\": 640", "\"width\": 640, \"D\": [0, 0, 0]")), HasSubstr("cam.json: D: must be 5 numbers"));
  EXPECT_THAT(error(with("\"width\": 640", "\"width\": 640, \"D\": [0, 0, 0, 0, 1000]")), HasSubstr("cam.json: D[4]: "));
  EXPECT_THAT(error("[1, 2]"), HasSubstr("cam.json"));
  EXPECT_THAT(error("{\"width\": "), HasSubstr("cam.json"));
}

}  // namespace
}  // namespace mog::io
