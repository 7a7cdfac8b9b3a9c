// The mog CLI run in-process: outputs, exit codes and error messages.

#include "run_mog.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/experiments/planning_experiment.hpp"
#include "mog/experiments/verdict_reference.hpp"
#include "mog/io/json_read.hpp"
#include "mog/io/timing_json.hpp"
#include "xml_check.hpp"

namespace mog::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using mog::test::mog;
using mog::test::Outcome;

// the document a replay page embeds (docs/replay.md).
io::Json replay_document(const std::string& page) {
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string open = R"(<script type="application/json" id="replay-data">)";
  const std::size_t at = html.find(open);
  if (at == std::string::npos) return {};
  const std::size_t from = at + open.size();
  return io::Json::parse(html.substr(from, html.find("</script>", from) - from));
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

TEST_F(Cli, CameraRenderWritesAFrameThatValidateReadsBack) {
  const std::string camera = file("cam.json", mog({"camera", "default", "--height", "0.8", "--tilt", "0.14", "--yaw", "0.3"}).out);
  const Outcome r = mog({"camera", "render", "--scene", MOG_SOURCE_DIR "/data/scenes/paper_table.json", "--out", path("frame"),
                         "--seed", "3", "--camera", camera, "--lighting", "window", "--table-color", "#808080"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  EXPECT_EQ(j["objects"], 33);
  EXPECT_EQ(j["files"]["color"], path("frame/color.png"));
  EXPECT_TRUE(j["gl"]["backend"] == "egl" || j["gl"]["backend"] == "osmesa") << j["gl"];
  const Outcome v = mog({"camera", "validate", path("frame")});
  ASSERT_EQ(v.code, 0) << v.err;
  const io::Json frame = io::Json::parse(v.out);
  EXPECT_EQ(frame["camera"], io::Json::parse(mog({"camera", "validate", "--color", path("frame/color.png"), "--depth",
                                                   path("frame/depth.png"), "--camera", camera})
                                                  .out)["camera"]);
  // most pixels read a depth between the nearest object top and the floor.
  EXPECT_GT(frame["depth_readings"].get<double>(), 0.9);
  EXPECT_GT(frame["depth_range_m"][0].get<double>(), 0.6);
  EXPECT_LT(frame["depth_range_m"][1].get<double>(), 2.0);
}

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

// two 25 mm cubes 2 mm into each other, as a camera might see two touching cubes.
constexpr const char* kOverlapping = R"({"objects": [{"id": "a", "shape": "small_yellow_cube", "pose": [0, 0, 0]},
  {"id": "b", "shape": "small_yellow_cube", "pose": [0.023, 0, 0]}, {"id": "c", "shape": "r_1", "pose": [0, 0.06, 0]}]})";

TEST_F(Cli, ValidateSeparatesOverlappingObjectsAndSaysWhichMoved) {
  const std::string scene = file("s.json", kOverlapping);
  const Outcome r = mog({"scene", "validate", scene});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("moved object \"a\" by 1.001 mm"));
  EXPECT_THAT(r.err, HasSubstr("moved object \"b\" by 1.001 mm"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("\"c\"")));
  const io::Json j = io::Json::parse(r.out);
  EXPECT_NEAR(j["objects"][0]["pose"][0].get<double>(), -0.0010005, 1e-12);
  EXPECT_NEAR(j["objects"][1]["pose"][0].get<double>(), 0.0240005, 1e-12);
  EXPECT_EQ(j["objects"][2]["pose"][1].get<double>(), 0.06);
  // the printed scene is valid even strictly.
  const std::string resolved = file("resolved.json", r.out);
  const Outcome again = mog({"scene", "validate", "--strict", resolved});
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(again.err.empty());
}

TEST_F(Cli, StrictAndSmallTolerancesRejectTheOverlap) {
  const std::string scene = file("s.json", kOverlapping);
  const Outcome strict = mog({"scene", "validate", "--strict", scene});
  EXPECT_EQ(strict.code, 2);
  EXPECT_THAT(strict.err, HasSubstr("objects[1]: object \"b\" overlaps object \"a\" (objects[0]) by 0.002 m\n"));
  const Outcome tight = mog({"scene", "validate", "--overlap-tolerance", "0.0015", scene});
  EXPECT_EQ(tight.code, 2);
  EXPECT_THAT(tight.err, HasSubstr("by 0.002 m, more than the overlap tolerance of 0.0015 m"));
  // --pose-sigma sets the tolerance: 0.2 mm and 0.2 degrees give 0.93 mm, 0.5 mm / 0.5 degrees 2.3 mm.
  EXPECT_EQ(mog({"scene", "validate", "--pose-sigma", "0.0002,0.0035", scene}).code, 2);
  EXPECT_EQ(mog({"scene", "validate", "--pose-sigma", "0.0005,0.0087", scene}).code, 0);
  // an explicit tolerance wins over the sigma.
  EXPECT_EQ(mog({"scene", "validate", "--pose-sigma", "0.0002,0.0035", "--overlap-tolerance", "0.003", scene}).code, 0);
}

TEST_F(Cli, CommandsReportTheAdjustmentInTheirOutput) {
  const std::string scene = file("s.json", kOverlapping);
  const Outcome plan = mog({"plan", "--scene", scene, "--group", "a,b"});
  ASSERT_EQ(plan.code, 0) << plan.err;
  const io::Json j = io::Json::parse(plan.out);
  ASSERT_TRUE(j.contains("observation"));
  EXPECT_EQ(j["observation"]["adjusted"].size(), 2u);
  EXPECT_EQ(j["observation"]["adjusted"][0]["id"], "a");
  EXPECT_NEAR(j["observation"]["adjusted"][0]["distance"].get<double>(), 0.0010005, 1e-12);
  EXPECT_NEAR(j["observation"]["overlaps"][0]["depth"].get<double>(), 0.002, 1e-12);
  EXPECT_EQ(j["observation"]["overlaps"][0]["objects"], io::Json::array({"a", "b"}));
  for (const auto& args : std::vector<std::vector<std::string>>{{"candidates", "--scene", scene},
                                                                 {"check", "--scene", scene, "--grasp", "0.012,0,0"}}) {
    const Outcome r = mog(args);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(io::Json::parse(r.out)["observation"]["adjusted"].size(), 2u) << args[0];
  }
  // nothing moved, nothing reported.
  const Outcome clean = mog({"plan"});
  ASSERT_EQ(clean.code, 0);
  EXPECT_FALSE(io::Json::parse(clean.out).contains("observation"));
  EXPECT_TRUE(clean.err.empty());
}

TEST_F(Cli, PlanWithAPoseSigmaVerifiesItsAnswer) {
  const Outcome r = mog({"plan", "--pose-sigma", "0.001,0.0175"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  EXPECT_EQ(j["ranking"], "predicted");
  ASSERT_TRUE(j["found"].get<bool>());
  ASSERT_TRUE(j.contains("verification"));
  EXPECT_GE(j["verification"]["verified"].get<std::size_t>(), 1u);
  EXPECT_LE(j["verification"]["copies_held"].get<std::size_t>(), 4u);
  EXPECT_GT(j["predicted_success"].get<double>(), 0.0);
  // the paper's planner: no prediction, no verification, and its own ranking named.
  const io::Json area = io::Json::parse(mog({"plan", "--ranking", "area"}).out);
  EXPECT_EQ(area["ranking"], "area");
  EXPECT_FALSE(area.contains("verification"));
  EXPECT_FALSE(area.contains("predicted_success"));
}

TEST_F(Cli, CheckWithAPoseSigmaReportsRobustness) {
  const Outcome r = mog({"check", "--grasp", "0,0,0", "--pose-sigma", "0.001,0.0175"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out)["robustness"];
  EXPECT_EQ(j["copies"], 256);
  const double share = j["admissible_share"].get<double>();
  EXPECT_GE(share, 0.0);
  EXPECT_LE(share, 1.0);
  EXPECT_LE(j["expected_success"].get<double>(), share);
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
  EXPECT_EQ(mog({"--version"}).out, "mog " MOG_VERSION "\n");  // CMake's project(VERSION)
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

TEST_F(Cli, PickClearsASmallTableAndPrintsThePapersMetrics) {
  const std::string table = file("table.json", R"({"objects": [
      {"id": "a", "shape": "rr_1", "pose": [0, -0.0065, 0.02]}, {"id": "b", "shape": "yy_1", "pose": [0, 0.0065, -0.02]},
      {"id": "c", "shape": "blue_pentagon", "pose": [0.12, 0.05, 0.4]}]})");
  const std::string replay = path("replay");
  const Outcome r = mog({"pick", "--scene", table, "--replay", replay, "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
  const io::Json j = io::Json::parse(r.out);
  for (const char* k : {"mode", "attempts", "successful_attempts", "success_rate_percent", "objects_total", "objects_picked",
                        "picked_percent", "pph", "planning_time_s", "objects_left", "attempts_log"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["objects_total"], 3);
  EXPECT_EQ(j["objects_picked"], 3);
  EXPECT_EQ(j["stop"]["reason"], "table_clear");
  ASSERT_FALSE(j["attempts_log"].empty());
  for (const char* k : {"group", "grasp", "objects_picked", "planning_time_s", "outcome", "reason"}) {
    EXPECT_TRUE(j["attempts_log"][0].contains(k)) << k;
  }
  EXPECT_EQ(j["replay"].size(), j["attempts"].get<std::size_t>() + 1);
  // progress on stderr without --quiet.
  const Outcome loud = mog({"pick", "--scene", table, "--mode", "single"});
  ASSERT_EQ(loud.code, 0) << loud.err;
  EXPECT_THAT(loud.err, ::testing::HasSubstr("pick: attempt 1:"));
  EXPECT_EQ(io::Json::parse(loud.out)["mode"], "single");
}

TEST_F(Cli, SceneGenerateWritesTablesThatPickReads) {
  const std::string out = path("t.json");
  const Outcome r = mog({"scene", "generate", "--preset", "paper-table", "--seed", "4", "--objects", "12", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const Outcome v = mog({"scene", "validate", out});
  ASSERT_EQ(v.code, 0) << v.err;
  EXPECT_EQ(io::Json::parse(v.out)["objects"].size(), 12u);
  const Outcome g = mog({"scene", "generate", "--preset", "paper-group", "--objects", "5", "--seed", "4"});
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_EQ(io::Json::parse(g.out)["objects"].size(), 5u);
  // the same seed, the same table.
  EXPECT_EQ(mog({"scene", "generate", "--preset", "paper-table", "--seed", "4"}).out,
            mog({"scene", "generate", "--preset", "paper-table", "--seed", "4"}).out);
}

TEST_F(Cli, ExperimentPickingRerunGivesTheSameCounts) {
  const auto counts = [&] {
    const Outcome r = mog({"experiment", "picking", "--tables", "1", "--objects", "6", "--quiet"});
    EXPECT_EQ(r.code, 0) << r.err;
    io::Json j = io::Json::parse(r.out);
    io::Json c = io::Json::object();
    for (const char* m : {"multi", "single"}) {
      c[m] = {j[m]["attempts"], j[m]["successful_attempts"], j[m]["objects_picked"], j[m]["failed_attempts"]};
    }
    return c;
  };
  const io::Json a = counts();
  EXPECT_GT(a["multi"][2].get<int>(), 0);
  EXPECT_EQ(counts(), a);
}

TEST_F(Cli, DemoPicksFromTheDefaultTableAndDrawsEveryAttempt) {
  const std::string out = path("demo");
  const Outcome r = mog({"demo", "--out", out, "--max-attempts", "2", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  EXPECT_EQ(j["mode"], "multi");
  EXPECT_EQ(j["objects_total"], 33);
  EXPECT_EQ(j["attempts"], 2);
  EXPECT_GT(j["objects_picked"].get<int>(), 0);
  EXPECT_EQ(j["stop"]["reason"], "attempt_limit");
  for (const char* f : {"attempt_001.svg", "attempt_002.svg", "final.svg"}) {
    const fs::path svg = fs::path(out) / f;
    ASSERT_TRUE(fs::exists(svg)) << svg;
    std::ifstream in(svg);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(test::parse_xml(text).ok) << svg;
  }
  const fs::path page = fs::path(out) / "replay.html";
  EXPECT_EQ(j["html"], page.string());
  ASSERT_TRUE(fs::exists(page));
  EXPECT_EQ(replay_document(page.string())["episodes"].size(), 2u);
}

TEST_F(Cli, PickWritesTheRunAsAReplayPage) {
  const std::string page = path("run.html");
  const Outcome r = mog({"pick", "--scene", MOG_SOURCE_DIR "/data/scenes/default.json", "--max-attempts", "3", "--html", page,
                         "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  EXPECT_EQ(j["html"], page);
  EXPECT_FALSE(j.contains("replay"));  // no SVGs without --replay
  const io::Json doc = replay_document(page);
  EXPECT_EQ(doc["version"], 2);
  EXPECT_EQ(doc["title"], "multi-object picking of " MOG_SOURCE_DIR "/data/scenes/default.json");
  EXPECT_EQ(doc["cell"]["bin"]["center"], io::Json::array({0.45, 0.0}));
  ASSERT_EQ(doc["episodes"].size(), j["attempts"].get<std::size_t>());
  EXPECT_EQ(doc["episodes"][0]["outcome"], j["attempts_log"][0]["outcome"]);
  EXPECT_EQ(doc["episodes"][0]["objects"].size(), 3u);
  // a folder that does not exist: refused before the run, nothing written
  const Outcome bad = mog({"pick", "--max-attempts", "1", "--html", path("no/such/dir/run.html"), "--quiet"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("does not exist"));
  EXPECT_TRUE(bad.out.empty());
  // a run without an attempt has no page: said so, nothing written
  const std::string big = file("big.json", R"({"objects": [{"id": "big", "vertices": [[-0.045, -0.045], [0.045, -0.045],
      [0.045, 0.045], [-0.045, 0.045]], "height": 0.03, "pose": [0, 0, 0]}]})");
  const Outcome none = mog({"pick", "--scene", big, "--html", path("none.html"), "--quiet"});
  EXPECT_EQ(none.code, 2);
  EXPECT_THAT(none.err, HasSubstr("none.html: no replay page: the run made no attempt (the planner found no grasp"));
  EXPECT_FALSE(fs::exists(path("none.html")));
}

}  // namespace
}  // namespace mog::cli

namespace mog::cli {
namespace {

TEST_F(Cli, CheckPrintsTheConditions) {
  const std::string scene = file("s.json", R"({"objects": [{"id": "a", "shape": "small_yellow_cube", "pose": [0, 0, 0]},
                                                            {"id": "b", "shape": "small_yellow_cube", "pose": [0.0, 0.05, 0]}]})");
  const Outcome r = mog({"check", "--scene", scene, "--grasp", "0,0,0"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  for (const char* key : {"grasp", "group", "collision", "colliding", "h0", "h_fmin", "diameter_ok", "areas", "area_ok",
                          "admissible", "reason"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["reason"], "area");  // b is outside S
  EXPECT_NEAR(j["areas"]["a"].get<double>(), 0.025 * 0.020, 1e-15);
  EXPECT_EQ(j["areas"]["b"].get<double>(), 0.0);
  const Outcome one = mog({"check", "--scene", scene, "--grasp", "0,0,0", "--group", "a"});
  ASSERT_EQ(one.code, 0) << one.err;
  const io::Json k = io::Json::parse(one.out);
  EXPECT_EQ(k["reason"], "admissible");
  EXPECT_EQ(k["group"], io::Json::array({"a"}));
  EXPECT_NEAR(k["h0"].get<double>(), 0.025, 1e-15);
}

TEST_F(Cli, PhysicsPresetAndTheFlagsThatOverrideIt) {
  const std::string scene = file("s.json", R"({"objects": [{"id": "a", "shape": "small_yellow_cube", "pose": [0, 0, 0]}]})");
  const auto simulate = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"check", "--scene", scene, "--grasp", "0,0,0", "--simulate"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome r = mog(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return io::Json::parse(r.out)["simulation"];
  };
  const io::Json mog_default = io::without_timing(simulate({}));
  const io::Json mog_named = io::without_timing(simulate({"--physics", "mog"}));
  EXPECT_EQ(mog_default, mog_named) << "mog is the default";
  EXPECT_EQ(mog_default["criterion"], "lift");
  EXPECT_LT(mog_default["steps"].get<int>(), 1000);
  const io::Json ref = simulate({"--physics", "reference"});
  EXPECT_EQ(ref["criterion"], "gap");
  EXPECT_EQ(ref["verdict"], "success");
  EXPECT_EQ(ref["steps"], 3000);  // 3 s of 1 ms steps
  EXPECT_NEAR(ref["sim_time_s"].get<double>(), 3.0, 1e-9);
  // a flag next to the preset overrides it; the rest of the preset stays.
  const io::Json lift = simulate({"--physics", "reference", "--criterion", "lift"});
  EXPECT_EQ(lift["criterion"], "lift");
  EXPECT_GT(lift["steps"].get<int>(), 3000);  // the fixed closing, then the lift
  const io::Json solid = simulate({"--criterion", "gap", "--physics", "reference", "--object-model", "solid"});
  EXPECT_EQ(solid["criterion"], "gap");
  EXPECT_EQ(solid["steps"], 3000);
  EXPECT_NE(solid["final_gap"], ref["final_gap"]);  // another object model
}

TEST_F(Cli, CheckRejectsUnknownIdsAndBadGrasps) {
  Outcome r = mog({"check", "--grasp", "0,0,0", "--group", "pentagon,nope"});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--group: unknown object id \"nope\" (the scene has: pentagon, thin, rect)"));
  r = mog({"check", "--grasp", "0,0"});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--grasp: expected X,Y,THETA"));
  EXPECT_EQ(mog({"check"}).code, 2);
  EXPECT_EQ(mog({"check", "--grasp", "0,0,0", "--group", "thin,thin"}).code, 2);
}

TEST_F(Cli, CandidatesListsRankedThenColliding) {
  const Outcome r = mog({"candidates", "--ranking", "area"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  EXPECT_GT(j["time_s"].get<double>(), 0.0);
  const io::Json& list = j["candidates"];
  ASSERT_EQ(list.size(), j["generated"].get<std::size_t>());
  const std::size_t free = j["collision_free"].get<std::size_t>();
  for (std::size_t i = 0; i < list.size(); ++i) {
    EXPECT_EQ(list[i]["reason"] == "collision", i >= free) << i;
    if (i > 0 && i < free) {
      EXPECT_GE(list[i - 1]["total_area"].get<double>(), list[i]["total_area"].get<double>());
    }
  }
}

TEST_F(Cli, CandidatesByDefaultListAdmissibleOnesByPredictedSuccess) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"candidates"},
                                               std::vector<std::string>{"candidates", "--pose-sigma", "0.001,0.0175"}}) {
    const Outcome r = mog(args);
    ASSERT_EQ(r.code, 0) << r.err;
    const io::Json j = io::Json::parse(r.out);
    EXPECT_EQ(j["ranking"], "predicted");
    const io::Json& list = j["candidates"];
    const std::size_t admissible = j["admissible"].get<std::size_t>();
    ASSERT_GT(admissible, 1u);
    for (std::size_t i = 0; i < list.size(); ++i) {
      EXPECT_EQ(list[i]["reason"] == "admissible", i < admissible) << i;
      EXPECT_EQ(list[i].contains("predicted_success"), i < admissible) << i;
      if (i > 0 && i < admissible) {
        // the order is the chance of landing in free space, then of holding
        const auto chance = [](const io::Json& c) {
          return c["predicted_success"].get<double>() * (1.0 - c.value("landing_risk", 0.0));
        };
        EXPECT_GE(chance(list[i - 1]), chance(list[i])) << i;
      }
    }
  }
}

TEST_F(Cli, CandidatesRejectsBadCounts) {
  EXPECT_EQ(mog({"candidates", "--positions", "0"}).code, 2);
  EXPECT_EQ(mog({"candidates", "--positions", "-3"}).code, 2);
  EXPECT_EQ(mog({"candidates", "--orientations", "abc"}).code, 2);
  EXPECT_EQ(mog({"candidates", "--scheme", "spiral"}).code, 2);
  EXPECT_EQ(mog({"candidates", "--seed", "-1"}).code, 2);
  EXPECT_EQ(mog({"candidates", "--positions", "20", "--orientations", "3", "--scheme", "random", "--seed", "4"}).code, 0);
}

TEST_F(Cli, RenderCandidatesWritesALegend) {
  const std::string out = path("c.svg");
  const Outcome r = mog({"render", "--candidates", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  EXPECT_GT(j["candidates"]["admissible"].get<int>(), 0);
  std::ifstream in(out);
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const test::XmlSummary x = test::parse_xml(svg);
  ASSERT_TRUE(x.ok);
  EXPECT_THAT(x.all_text, HasSubstr("admissible ("));
  EXPECT_THAT(x.all_text, HasSubstr("collision ("));
}

}  // namespace
}  // namespace mog::cli

namespace mog::cli {
namespace {

TEST_F(Cli, PlanPrintsTheIssueFields) {
  const Outcome r = mog({"plan"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  for (const char* key : {"method", "found", "grasp", "group", "candidates", "filtered", "simulated", "planning_time_s",
                          "h_fmin", "criterion"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["method"], "gp");
  EXPECT_TRUE(j["found"].get<bool>());
  EXPECT_EQ(j["grasp"].size(), 3u);
  EXPECT_EQ(j["criterion"], "lift");
  EXPECT_GT(j["candidates"]["generated"].get<int>(), j["candidates"]["collision_free"].get<int>());
  EXPECT_EQ(j["simulation"]["verdict"], "success");
}

TEST_F(Cli, PlanBaselinesAndFlags) {
  for (const char* m : {"rand-phys", "rank-phys", "rand-fil-phys"}) {
    const Outcome r = mog({"plan", "--method", m, "--seed", "3", "--criterion", "gap"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(io::Json::parse(r.out)["method"], m);
  }
  EXPECT_EQ(mog({"plan", "--method", "best"}).code, 2);
  EXPECT_EQ(mog({"plan", "--threads", "0"}).code, 2);
  EXPECT_EQ(mog({"plan", "--criterion", "wobble"}).code, 2);
  EXPECT_EQ(mog({"plan", "--group", "ghost"}).code, 2);
}

TEST_F(Cli, PlanIsTheSameWithTwoThreads) {
  const io::Json a = io::Json::parse(mog({"plan", "--threads", "1"}).out);
  const io::Json b = io::Json::parse(mog({"plan", "--threads", "2"}).out);
  EXPECT_EQ(a["grasp"], b["grasp"]);
  EXPECT_EQ(a["simulated"], b["simulated"]);
}

TEST_F(Cli, CheckSimulate) {
  const Outcome r = mog({"check", "--grasp", "0.003646,-0.009775,1.795196", "--simulate"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  ASSERT_TRUE(j.contains("simulation"));
  for (const char* key : {"verdict", "held", "sim_time_s", "wall_time_s"}) EXPECT_TRUE(j["simulation"].contains(key)) << key;
  EXPECT_EQ(j["simulation"]["verdict"], "success");
  EXPECT_EQ(j["simulation"]["held"].size(), 3u);
}

TEST_F(Cli, RenderSimulateWritesFrames) {
  const std::string out = path("frames");
  const Outcome r = mog({"render", "--grasp", "0.003646,-0.009775,1.795196", "--simulate", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  ASSERT_GT(j["frames"].size(), 5u);
  for (const auto& f : j["frames"]) {
    std::ifstream in(f.get<std::string>());
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_TRUE(test::parse_xml(svg).ok) << f;
  }
  EXPECT_EQ(mog({"render", "--simulate", "--out", out}).code, 2);  // needs --grasp
  // the replay page, alone or with the frames
  const std::string html = path("replay.html");
  const Outcome page = mog({"render", "--grasp", "0.003646,-0.009775,1.795196", "--simulate", "--html", html});
  ASSERT_EQ(page.code, 0) << page.err;
  const io::Json pj = io::Json::parse(page.out);
  EXPECT_EQ(pj["html"], html);
  EXPECT_FALSE(pj.contains("frames"));
  EXPECT_EQ(pj["simulation"]["verdict"], "success");
  std::ifstream in(html);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("\"format\":\"mog-replay\""));
  const Outcome both = mog({"render", "--grasp", "0.003646,-0.009775,1.795196", "--simulate", "--html",
                            path("both.html"), "--out", path("both")});
  ASSERT_EQ(both.code, 0) << both.err;
  EXPECT_GT(io::Json::parse(both.out)["frames"].size(), 5u);
  EXPECT_TRUE(fs::exists(path("both.html")));
  const std::string blocker = file("not_a_dir", "x");
  EXPECT_EQ(mog({"render", "--grasp", "0,0,0", "--simulate", "--out", blocker}).code, 2);
}

TEST_F(Cli, ExperimentVerdictsRecordsAndAgreesWithItself) {
  const std::string set = path("v.jsonl");
  const Outcome r = mog({"experiment", "verdicts", "--record", set, "--objects", "3", "--combinations", "1", "--scenes",
                         "1", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json rec = io::Json::parse(r.out);
  EXPECT_EQ(rec["scenes"], 1);
  EXPECT_GE(rec["checks"].get<int>(), 5);
  const Outcome c = mog({"experiment", "verdicts", "--compare", set, "--threads", "2", "--quiet", "--out", path("c.json")});
  ASSERT_EQ(c.code, 0) << c.err;
  const io::Json cmp = io::Json::parse(c.out);
  EXPECT_EQ(cmp["checks"], rec["checks"]);
  EXPECT_EQ(cmp["agreement"], 1.0);
  EXPECT_TRUE(cmp["differences"].empty());
  EXPECT_TRUE(fs::exists(path("c.json")));
  // one of --record and --compare; a broken set names the file and the line.
  EXPECT_EQ(mog({"experiment", "verdicts"}).code, 2);
  EXPECT_EQ(mog({"experiment", "verdicts", "--record", set, "--compare", set}).code, 2);
  const Outcome bad = mog({"experiment", "verdicts", "--compare", file("bad.jsonl", "{\"mog_verdicts\": 3}\n")});
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("bad.jsonl: line 1.mog_verdicts: must be 1"));
}

TEST_F(Cli, ExperimentVerdictsReportsProgressOnTheCommandsErrorStream) {
  const std::string set = path("v.jsonl");
  const Outcome r = mog({"experiment", "verdicts", "--record", set, "--objects", "2", "--combinations", "1", "--scenes", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  const int checks = io::Json::parse(r.out)["checks"].get<int>();
  const std::string done = "experiment: " + std::to_string(checks) + "/" + std::to_string(checks) + " checks";
  EXPECT_THAT(r.err, HasSubstr(done));
  const Outcome c = mog({"experiment", "verdicts", "--compare", set});
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_THAT(c.err, HasSubstr(done));
  EXPECT_EQ(mog({"experiment", "verdicts", "--compare", set, "--quiet"}).err, "");
}

TEST_F(Cli, ExperimentVerdictsCompareRefusesTheFlagsOfARecording) {
  // --compare replays the set's own checks, scenes and criterion under mog's physics:
  // a flag that would draw or simulate another set is refused, naming it.
  const std::string set = path("v.jsonl");
  ASSERT_EQ(mog({"experiment", "verdicts", "--record", set, "--objects", "2", "--combinations", "1", "--scenes", "1",
                 "--quiet"})
                .code,
            0);
  for (const std::vector<std::string>& flag : std::vector<std::vector<std::string>>{{"--physics", "reference"},
                                                                                     {"--criterion", "gap"},
                                                                                     {"--object-model", "hollow"},
                                                                                     {"--seed", "3"},
                                                                                     {"--objects", "3"},
                                                                                     {"--combinations", "2"},
                                                                                     {"--scenes", "2"}}) {
    const Outcome r = mog({"experiment", "verdicts", "--compare", set, "--quiet", flag[0], flag[1], "--out", path("c.json")});
    EXPECT_EQ(r.code, 2) << flag[0];
    EXPECT_THAT(r.err, HasSubstr("mog: error: " + flag[0] + ": is for --record")) << r.err;
    EXPECT_EQ(r.out, "") << flag[0];
    EXPECT_FALSE(fs::exists(path("c.json"))) << flag[0];
  }
  const Outcome every = mog({"experiment", "verdicts", "--record", path("w.jsonl"), "--every", "2", "--quiet"});
  EXPECT_EQ(every.code, 2);
  EXPECT_THAT(every.err, HasSubstr("--every: is for --compare"));
  EXPECT_FALSE(fs::exists(path("w.jsonl")));
  // what --compare takes: --every, --threads, --out, --quiet.
  EXPECT_EQ(mog({"experiment", "verdicts", "--compare", set, "--every", "2", "--threads", "2", "--quiet"}).code, 0);
}

TEST_F(Cli, ExperimentVerdictsDrawsNoFigureAndSaysSo) {
  const Outcome help = mog({"experiment", "verdicts", "--help"});
  ASSERT_EQ(help.code, 0);
  EXPECT_THAT(help.out, ::testing::Not(HasSubstr("--plot")));
  const Outcome r = mog({"experiment", "verdicts", "--record", path("v.jsonl"), "--plot", path("v.svg")});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--plot"));
  EXPECT_FALSE(fs::exists(path("v.jsonl")));
}

TEST_F(Cli, ProtocolFlagsShowTheExperimentsOwnDefaults) {
  // --help shows the defaults of the library's option structs, which the flags are bound to.
  const auto shows = [](const std::string& help, const std::string& flag, const std::string& value) {
    const std::size_t at = help.find("  " + flag + " ");
    if (at == std::string::npos) return false;
    const std::string line = help.substr(at, help.find('\n', at) - at);
    return line.ends_with("=" + value) || line.find("=" + value + " ") != std::string::npos;
  };
  const experiments::VerdictReferenceOptions verdicts;
  const std::string v = mog({"experiment", "verdicts", "--help"}).out;
  EXPECT_TRUE(shows(v, "--combinations", std::to_string(verdicts.run.combinations))) << v;
  EXPECT_TRUE(shows(v, "--scenes", std::to_string(verdicts.run.scenes_per_combination))) << v;
  EXPECT_TRUE(shows(v, "--seed", std::to_string(verdicts.run.seed))) << v;
  const experiments::PlanningExperimentOptions planning;
  const std::string p = mog({"experiment", "planning", "--help"}).out;
  EXPECT_TRUE(shows(p, "--combinations", std::to_string(planning.run.combinations))) << p;
  EXPECT_TRUE(shows(p, "--scenes", std::to_string(planning.run.scenes_per_combination))) << p;
  EXPECT_TRUE(shows(p, "--objects", "2,3,4,5,6,7")) << p;
  EXPECT_TRUE(shows(p, "--threads", "1")) << p;
  EXPECT_TRUE(shows(p, "--physics", "mog")) << p;
}

TEST_F(Cli, PhysicsPresetAppliesBeforeTheFlagsThatOverrideIt) {
  // the criterion of the results, whichever order --physics and --criterion come in.
  const std::vector<std::string> run{"experiment", "planning", "--objects", "2", "--combinations", "1", "--scenes", "1",
                                     "--methods", "gp", "--quiet"};
  const auto criterion = [&](std::vector<std::string> flags) {
    flags.insert(flags.begin(), run.begin(), run.end());
    const Outcome r = mog(flags);
    EXPECT_EQ(r.code, 0) << r.err;
    return io::Json::parse(r.out)["options"]["criterion"].get<std::string>();
  };
  EXPECT_EQ(criterion({}), "lift");
  EXPECT_EQ(criterion({"--physics", "reference"}), "gap");
  EXPECT_EQ(criterion({"--physics", "reference", "--criterion", "lift"}), "lift");
  EXPECT_EQ(criterion({"--criterion", "lift", "--physics", "reference"}), "lift");
  EXPECT_EQ(criterion({"--criterion", "gap"}), "gap");
}

TEST_F(Cli, ExperimentScenesWritesValidSceneFiles) {
  const std::string out = path("scenes");
  const Outcome r = mog({"experiment", "scenes", "--objects", "2,7", "--combinations", "1", "--scenes", "2", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Json j = io::Json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 4u);
  for (const auto& f : j["files"]) {
    const Outcome v = mog({"scene", "validate", f["file"].get<std::string>()});
    ASSERT_EQ(v.code, 0) << v.err;
    EXPECT_EQ(io::Json::parse(v.out)["objects"].size(), f["objects"].get<std::size_t>());
  }
  EXPECT_EQ(mog({"experiment", "scenes", "--objects", "8", "--out", out}).code, 2);
}

}  // namespace
}  // namespace mog::cli
