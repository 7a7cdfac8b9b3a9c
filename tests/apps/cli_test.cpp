// The mog CLI run in-process: outputs, exit codes and error messages.

#include "cli.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/json_read.hpp"
#include "xml_check.hpp"

namespace mog::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Outcome {
  int code;
  std::string out;
  std::string err;
};

Outcome mog(std::vector<std::string> args) {
  args.insert(args.begin(), "mog");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mog_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& content) const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << content;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(Cli, ObjectsListsThirtyFourShapes) {
  const Outcome r = mog({"objects"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j.size(), 34u);
  EXPECT_EQ(j[0]["name"], "blue_quad");
}

TEST_F(Cli, ObjectsWithExtraLibrary) {
  const std::string lib = file("lib.json", R"({"objects": [{"name": "puck", "vertices": [[0,0],[0.03,0],[0.03,0.03],[0,0.03]], "height": 0.01}]})");
  const Outcome r = mog({"--library", lib, "objects"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(io::Json::parse(r.out).size(), 35u);
  const std::string scene = file("s.json", R"({"objects": [{"id": "p", "shape": "puck", "pose": [0,0,0]}]})");
  EXPECT_EQ(mog({"scene", "validate", scene, "--library", lib}).code, 0);
  EXPECT_EQ(mog({"scene", "validate", scene}).code, 2);
}

TEST_F(Cli, ValidateNormalises) {
  const std::string scene = file("s.json", R"({"objects": [{"id": "a", "shape": "r_1", "pose": [0, 0, 6.5]}]})");
  const Outcome r = mog({"scene", "validate", scene});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  EXPECT_NEAR(j["objects"][0]["pose"][2].get<double>(), 6.5 - 2 * 3.141592653589793, 1e-12);
  EXPECT_EQ(j["gripper"]["opening"], 0.075);
}

TEST_F(Cli, ValidateDefaultSceneWithoutFile) {
  const Outcome r = mog({"scene", "validate"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(io::Json::parse(r.out)["objects"].size(), 3u);
}

TEST_F(Cli, BadSceneExitsTwoWithFileFieldAndValue) {
  const std::string scene = file("bad.json", R"({"objects": [{"id": "a", "shape": "r_1", "pose": [0, 0, "x"]}]})");
  const Outcome r = mog({"scene", "validate", scene});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_THAT(r.err, HasSubstr("bad.json: objects[0].pose[2]: must be a number, got a string \"x\""));
}

TEST_F(Cli, BadFlagsExitTwo) {
  EXPECT_EQ(mog({}).code, 2);
  EXPECT_EQ(mog({"frobnicate"}).code, 2);
  EXPECT_EQ(mog({"scene"}).code, 2);
  EXPECT_EQ(mog({"render"}).code, 2);  // --out is required
  const Outcome r = mog({"render", "--grasp", "1,2", "--out", path("x.svg")});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--grasp"));
  EXPECT_FALSE(fs::exists(path("x.svg")));
  EXPECT_EQ(mog({"render", "--out", path("x.svg"), "--width", "-5"}).code, 2);
}

TEST_F(Cli, HelpAndVersionExitZero) {
  EXPECT_EQ(mog({"--help"}).code, 0);
  EXPECT_THAT(mog({"render", "--help"}).out, HasSubstr("--grasp"));
  EXPECT_THAT(mog({"--version"}).out, HasSubstr("mog 0.1.0"));
}

TEST_F(Cli, RenderWritesParsableSvg) {
  const std::string out = path("scene.svg");
  const Outcome r = mog({"render", "--grasp", "0,0,1.5707963", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(io::Json::parse(r.out)["out"], out);
  std::ifstream in(out);
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const test::XmlSummary x = test::parse_xml(svg);
  ASSERT_TRUE(x.ok);
  EXPECT_EQ(x.polygons, 6);
}

TEST_F(Cli, RenderOfBadSceneWritesNothing) {
  const std::string scene = file("bad.json", R"({"objects": [{"id": "a", "shape": "nope", "pose": [0, 0, 0]}]})");
  const Outcome r = mog({"render", "--scene", scene, "--out", path("x.svg")});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown shape \"nope\""));
  EXPECT_FALSE(fs::exists(path("x.svg")));
  const Outcome r2 = mog({"render", "--out", path("no/such/dir/x.svg")});
  EXPECT_EQ(r2.code, 2);
  EXPECT_THAT(r2.err, HasSubstr("does not exist"));
}

TEST_F(Cli, DemoRunsOnTheDefaultScene) {
  const std::string out = path("demo.svg");
  const Outcome r = mog({"demo", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_EQ(io::Json::parse(r.out)["objects"].size(), 3u);
}

}  // namespace
}  // namespace mog::cli
