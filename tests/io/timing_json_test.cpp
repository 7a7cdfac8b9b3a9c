// Measured times in JSON: written under the listed names, and left out at any depth.

#include "mog/io/timing_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "mog/io/pick_json.hpp"
#include "mog/io/plan_json.hpp"

namespace mog::io {
namespace {

bool listed(std::string_view key) {
  const auto keys = timing_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

TEST(TimingJson, EveryTimeAResultWritesIsListed) {
  plan::PlanResult plan;
  plan.timing = {0.1, 0.2, 0.3, {0.05}};
  physics::SimulationResult sim;
  sim.timing.wall_s = 0.4;
  plan.simulation = sim;
  const model::Scene empty = model::Scene::make({});
  const Json p = plan_to_json(empty, plan, physics::SuccessCriterion::lift);
  EXPECT_EQ(p["planning_time_s"], 0.3);
  EXPECT_EQ(p["candidates_time_s"], 0.1);
  EXPECT_EQ(p["simulator_setup_time_s"], 0.2);
  EXPECT_EQ(p["simulation"]["wall_time_s"], 0.4);
  physics::Execution e;
  e.timing.wall_s = 0.5;
  const Json x = execution_to_json(e);
  EXPECT_EQ(x["wall_time_s"], 0.5);
  for (const char* k : {"planning_time_s", "candidates_time_s", "simulator_setup_time_s", "wall_time_s"}) EXPECT_TRUE(listed(k)) << k;
  // what is left is the deterministic part: the same for two results that differ only in time.
  plan::PlanResult later = plan;
  later.timing = {1.0, 2.0, 3.0, {4.0}};
  later.simulation->timing.wall_s = 5.0;
  EXPECT_NE(p, plan_to_json(empty, later, physics::SuccessCriterion::lift));
  EXPECT_EQ(without_timing(p), without_timing(plan_to_json(empty, later, physics::SuccessCriterion::lift)));
}

TEST(TimingJson, TimesAreLeftOutAtAnyDepthAndNothingElseIs) {
  const Json j = Json::parse(R"({"wall_time_s": 1, "steps": 3, "a": [{"pph": 2, "picked": 4}, [{"time_s": 5}]],
                                 "b": {"planning_time_s": {"mean": 1}, "sim_time_s": 0.2}})");
  const Json expected = Json::parse(R"({"steps": 3, "a": [{"picked": 4}, [{}]], "b": {"sim_time_s": 0.2}})");
  EXPECT_EQ(without_timing(j), expected);
  EXPECT_FALSE(listed("sim_time_s"));  // simulated time is deterministic
  EXPECT_FALSE(listed("motion_time_s"));  // the arm's time is a model, not a measurement
}

}  // namespace
}  // namespace mog::io
