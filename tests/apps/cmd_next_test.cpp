// mog next: one step per call, the run kept in a state file whose options are fixed;
// reports; hostile robot blocks and reports are exit 2 with the field named.

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/file_io.hpp"
#include "mog/io/json_read.hpp"
#include "run_mog.hpp"
#include "temp_folder.hpp"

namespace mog::cli {
namespace {

using ::testing::HasSubstr;
using test::mog;

class Next : public test::TempFolderTest {
 protected:
  std::string scene() const { return std::string(MOG_SOURCE_DIR) + "/data/scenes/three_in_a_row.json"; }
  std::string robot(const std::string& block) { return file("robot.json", block); }
  static io::Json json(const test::Outcome& o) { return io::parse_json(o.out, "stdout"); }
};

constexpr const char* kRobot = R"({"base_from_table": [[1, 0, 0, 0], [0, 1, 0, 0.55], [0, 0, 1, 0.02], [0, 0, 0, 1]]})";

TEST_F(Next, OneShotGivesTheLargestGroupsGraspAndWritesNothing) {
  const test::Outcome o = mog({"next", "--scene", scene()});
  ASSERT_EQ(o.code, 0) << o.err;
  const io::Json j = json(o);
  EXPECT_EQ(j["step"]["attempt"], 1);
  EXPECT_EQ(j["step"]["group"], io::Json::array({"a", "b", "c"}));
  EXPECT_EQ(j["step"]["grasp"].size(), 3u);
  EXPECT_FALSE(j["step"].contains("grasp_pose"));  // no robot
  EXPECT_EQ(j["metrics"]["attempts"], 0);
  EXPECT_TRUE(std::filesystem::is_empty(dir_));
}

TEST_F(Next, AStateFileCarriesTheRunFromCallToCall) {
  const std::string state = path("state.json");
  const std::string r = robot(kRobot);
  test::Outcome o = mog({"next", "--scene", scene(), "--state", state, "--robot", r, "--max-attempts", "3"});
  ASSERT_EQ(o.code, 0) << o.err;
  io::Json j = json(o);
  EXPECT_EQ(j["state"], state);
  EXPECT_EQ(j["step"]["grasp_pose"]["header"]["frame_id"], "base_link");
  EXPECT_EQ(j["step"]["allowed_touch_objects"], j["step"]["group"]);
  const io::Json first_group = j["step"]["group"];
  // the grasp failed and nothing moved: that group is not planned again.
  o = mog({"next", "--scene", scene(), "--state", state, "--report", "failed"});
  ASSERT_EQ(o.code, 0) << o.err;
  j = json(o);
  EXPECT_EQ(j["step"]["attempt"], 2);
  EXPECT_NE(j["step"]["group"], first_group);
  EXPECT_EQ(j["metrics"]["attempts"], 1);
  // the same options again are fine; others are refused
  o = mog({"next", "--scene", scene(), "--state", state, "--max-attempts", "3", "--report", "picked:a"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(json(o)["metrics"]["objects_picked"], 1);
  o = mog({"next", "--scene", scene(), "--state", state, "--max-attempts", "4"});
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.err, HasSubstr("--max-attempts: differs from the options the state file"));
  o = mog({"next", "--scene", scene(), "--state", state, "--friction-model", "frictional"});
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.err, HasSubstr("--friction-model: differs from the options the state file"));
  o = mog({"next", "--scene", scene(), "--state", state, "--object-orientations"});
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.err, HasSubstr("--object-orientations: differs from the options the state file"));
  // multi+push's own defaults are what it plans with: giving them again is fine, another is not.
  const std::string pushing = path("push.json");
  o = mog({"next", "--scene", scene(), "--state", pushing, "--mode", "multi+push"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(io::parse_json(io::read_text_file(pushing), pushing)["options"]["friction_model"], nullptr);
  o = mog({"next", "--scene", scene(), "--state", pushing, "--friction-model", "frictional", "--object-orientations"});
  EXPECT_EQ(o.code, 0) << o.err;
  o = mog({"next", "--scene", scene(), "--state", pushing, "--friction-model", "frictionless"});
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.err, HasSubstr("--friction-model: differs from the options the state file"));
  // the limit of the state's options ends the run
  o = mog({"next", "--scene", scene(), "--state", state, "--report", "failed"});
  ASSERT_EQ(o.code, 0) << o.err;
  j = json(o);
  EXPECT_TRUE(j["step"].is_null());
  EXPECT_EQ(j["stop"]["reason"], "attempt_limit");
  const io::Json s = io::parse_json(io::read_text_file(state), state);
  EXPECT_EQ(s["attempts"].size(), 3u);
  EXPECT_EQ(s["options"]["max_attempts"], 3);
  EXPECT_TRUE(s["options"]["robot"].is_object());
}

// the frictional model sets the criterion: another one with it is refused, naming the flag.
TEST_F(Next, ACriterionBesideTheFrictionalModelIsRefused) {
  test::Outcome o = mog({"next", "--scene", scene(), "--mode", "multi+push", "--criterion", "gap"});
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.err, HasSubstr("--criterion: is set by the frictional model (lift-frictional), which multi+push"));
  o = mog({"next", "--scene", scene(), "--mode", "multi", "--friction-model", "frictional", "--criterion", "gap"});
  EXPECT_EQ(o.code, 2);
  o = mog({"next", "--scene", scene(), "--mode", "multi+push", "--friction-model", "frictionless", "--criterion", "gap"});
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(mog({"next", "--scene", scene(), "--mode", "multi", "--criterion", "gap"}).code, 0);
}

TEST_F(Next, BadReportsAreRefused) {
  test::Outcome o = mog({"next", "--scene", scene(), "--report", "failed"});
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.err, HasSubstr("--report: needs --state"));
  const std::string state = path("state.json");
  ASSERT_EQ(mog({"next", "--scene", scene(), "--state", state}).code, 0);
  const std::string before = io::read_text_file(state);
  o = mog({"next", "--scene", scene(), "--state", state, "--report", "picked:a,zz"});
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.err, HasSubstr("--report: picked: object \"zz\" was not on the table"));
  o = mog({"next", "--scene", scene(), "--state", state, "--report", "done"});
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(io::read_text_file(state), before);  // nothing half-written
}

TEST_F(Next, HostileRobotBlocksAreExitTwoNamingTheField) {
  const std::string state = path("state.json");
  const struct {
    const char* block;
    const char* message;
  } cases[] = {
      {R"({"base_from_table": [[2, 0, 0, 0], [0, 1, 0, 0.55], [0, 0, 1, 0.02], [0, 0, 0, 1]]})", "base_from_table"},
      {R"({"base_from_table": [[1, 0, 0, "NaN"], [0, 1, 0, 0.55], [0, 0, 1, 0.02], [0, 0, 0, 1]]})",
       "base_from_table[0][3]"},
      {R"({"base_from_table": [[1, 0, 0, 0], [0, 1, 0, 0.55], [0, 0, 1, 0.02], [0, 0, 0, 1]], "bin_drop": [0, -1.5, 0.1]})",
       "bin_drop: lies"},
      {R"({"base_from_table": [[1, 0, 0, 0], [0, 1, 0, 0.55], [0, 0, 1, 0.02], [0, 0, 0, 1]], "reach": -1})", "reach"},
  };
  for (const auto& c : cases) {
    const std::string r = robot(c.block);
    const test::Outcome o = mog({"next", "--scene", scene(), "--state", state, "--robot", r});
    EXPECT_EQ(o.code, 2) << c.block;
    EXPECT_THAT(o.err, HasSubstr(r + ": " + c.message)) << c.block;
    EXPECT_TRUE(o.out.empty());
    EXPECT_FALSE(std::filesystem::exists(state));
  }
  // a drop point the robot reaches, beside the simulated cell's bin: mog pick refuses it.
  const std::string r = robot(R"({"base_from_table": [[1, 0, 0, 0], [0, 1, 0, 0.55], [0, 0, 1, 0.02], [0, 0, 0, 1]],
                                  "bin_drop": [0.2, 0.0, 0.15]})");
  const test::Outcome o = mog({"pick", "--scene", scene(), "--robot", r, "--quiet"});
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.err, HasSubstr(r + ": bin_drop: the drop point (0.2, 0) m lies outside the cell's bin"));
}

}  // namespace
}  // namespace mog::cli
