// The picker's state through JSON text: read back it is the same state, and a run
// resumed from it at every step is the run that never stopped. Steps and reports as the
// CLI reads them.

#include "mog/io/timing_json.hpp"
#include "mog/io/picker_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/pick_json.hpp"
#include "mog/io/robot_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;

model::SceneObject obj(const char* id, const char* shape, double x, double y, double yaw) {
  return {id, *builtin_library().find(shape), {x, y, yaw}};
}

model::Scene table() {
  return model::Scene::make({obj("a1", "rr_1", 0.0, -0.0065, 0.0), obj("a2", "yy_1", 0.0, 0.0065, 0.0),
                             obj("b1", "r_1", 0.15, -0.0045, 0.0), obj("b2", "y_1", 0.15, 0.0045, 0.0),
                             obj("b3", "gr_1", 0.15, 0.0135, 0.0), obj("cube", "small_yellow_cube", -0.15, 0.05, 0.3)});
}

// every other grasp fails; the ones that work pick what reaches into S.
struct Table {
  model::Scene now = table();
  int executed = 0;
  pick::StepReport execute(const pick::Step& s) {
    const bool fail = executed++ % 2 == 0;
    const grasp::GraspGeometry geo = grasp::grasp_geometry(s.grasp, now.gripper());
    std::vector<model::SceneObject> left;
    std::vector<std::string> picked;
    for (const model::SceneObject& o : now.objects()) {
      const bool in_s = geom::intersection_area(o.footprint().vertices(), grasp::ring(geo.region)) > 1e-9;
      if (in_s && !fail) {
        picked.push_back(o.id());
      } else {
        left.push_back(o);
      }
    }
    now = model::Scene::make(std::move(left), now.gripper());
    return pick::StepReport::picked(picked);
  }
};

pick::PickingOptions options() {
  pick::PickingOptions o;
  o.mode = pick::PickMode::single;
  o.seed = 5;
  o.camera.noise = {0.0005, 0.004};
  o.planner.pose_sigma = model::PoseSigma{0.0005, 0.004};
  o.max_attempts = 20;
  o.robot = pick::Robot{};
  o.robot->base_from_table = {1, 0, 0, 0, 0, 1, 0, 0.55, 0, 0, 1, 0.02, 0, 0, 0, 1};
  return o;
}


std::string state_text(const pick::Picker& p) { return picker_state_to_json(p.state()).dump(); }

pick::Picker resumed(const pick::Picker& p) {
  return pick::Picker::from_state(picker_state_from_json(parse_json(state_text(p), "state.json")));
}

TEST(PickerJson, ARunResumedFromItsStateAtEveryStepIsTheRunThatNeverStopped) {
  Table t1, t2;
  pick::Picker straight(options());
  pick::Picker hopping(options());
  for (int k = 0; k < 30; ++k) {
    const std::optional<pick::Step> a = straight.next(t1.now);
    hopping = resumed(hopping);  // a new process for every call
    const std::optional<pick::Step> b = hopping.next(t2.now);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (!a) break;
    EXPECT_EQ(without_timing(step_to_json(*a)), without_timing(step_to_json(*b)));
    // the step as printed, read back, is the step
    EXPECT_EQ(step_to_json(step_from_json(parse_json(step_to_json(*b).dump(), "step"))), step_to_json(*b));
    hopping = resumed(hopping);
    if (k % 3 == 1) {
      t1.execute(*a);  // unreported: the next observation tells
      t2.execute(*b);
    } else {
      straight.report(*a, t1.execute(*a));
      hopping.report(*b, t2.execute(*b));
    }
  }
  EXPECT_EQ(without_timing(picking_to_json(straight.result())), without_timing(picking_to_json(hopping.result())));
  EXPECT_GE(straight.metrics().attempts, 4u);
  EXPECT_LT(straight.metrics().success_rate_percent, 100.0);
  EXPECT_GT(straight.metrics().objects_picked, 2u);
}

TEST(PickerJson, TheStateReadsBackAsItWasWritten) {
  Table t;
  pick::Picker p(options());
  const std::optional<pick::Step> s = p.next(t.now);
  ASSERT_TRUE(s);
  p.report(*s, pick::StepReport::success());  // waits for the next observation's ids
  const Json j = picker_state_to_json(p.state());
  EXPECT_EQ(j["format"], "mog-picker-state");
  EXPECT_EQ(j["pending_report"], "success");
  EXPECT_TRUE(j["pending"].contains("grasp_pose"));
  EXPECT_EQ(picker_state_to_json(picker_state_from_json(parse_json(j.dump(), "s"))), j);
  const pick::PickingOptions o = picking_options_state_from_json(j["options"], "options");
  EXPECT_EQ(picking_options_state_to_json(o), j["options"]);
  EXPECT_EQ(o.planner.pose_sigma->theta_rad, 0.004);
  EXPECT_DOUBLE_EQ(o.robot->base_from_table[7], 0.55);
}

TEST(PickerJson, ABrokenStateIsRefusedWithTheField) {
  pick::Picker p(options());
  Json j = picker_state_to_json(p.state());
  Json bad = j;
  bad["format"] = "mog-replay";
  EXPECT_THROW(picker_state_from_json(bad), InputError);
  bad = j;
  bad["draws"][2] = "0x12";
  try {
    picker_state_from_json(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "draws[2]");
  }
  bad = j;
  bad["options"]["planner"]["method"] = "best";
  EXPECT_THROW(picker_state_from_json(bad), InputError);
  bad = j;
  bad["options"]["robot"]["bin_drop"] = Json::array({3.0, 0.0, 0.1});
  try {
    picker_state_from_json(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "options.robot.bin_drop");
  }
}

TEST(PickerJson, APushStepAndItsStateReadBack) {
  pick::PickingOptions o;
  o.mode = pick::PickMode::multi_push;
  o.push.reach_m = 0.09;
  o.push.gather_reach_m = 0.25;
  pick::Picker p(o);
  const model::Scene apart =
      model::Scene::make({obj("a", "small_yellow_cube", 0.0, 0.0, 0.0), obj("b", "small_yellow_cube", 0.06, 0.03, 0.3)});
  const std::optional<pick::Step> s = p.next(apart);
  ASSERT_TRUE(s && s->push);
  const Json step = step_to_json(*s);
  EXPECT_EQ(step["pushed"], s->pushed);
  EXPECT_EQ(step_to_json(step_from_json(parse_json(step.dump(), "step"))), step);
  const Json j = picker_state_to_json(p.state());
  EXPECT_TRUE(j["pending"].contains("push"));
  EXPECT_EQ(picker_state_to_json(picker_state_from_json(parse_json(j.dump(), "s"))), j);
  EXPECT_EQ(j["options"]["mode"], "multi+push");
  // the pushes' reaches travel with the state.
  const pick::PickingOptions back = picking_options_state_from_json(j["options"], "options");
  EXPECT_DOUBLE_EQ(back.push.reach_m, 0.09);
  EXPECT_DOUBLE_EQ(back.push.gather_reach_m, 0.25);
  // the friction model: unset (the mode's) or given, and nothing else.
  EXPECT_TRUE(j["options"]["friction_model"].is_null());
  EXPECT_FALSE(back.friction_model);
  Json chosen = j["options"];
  chosen.erase("friction_model");  // a state written before multi+push had a model of its own
  EXPECT_EQ(picking_options_state_from_json(chosen, "options").friction_model, physics::FrictionModel::frictionless);
  chosen["friction_model"] = "frictionless";
  EXPECT_EQ(picking_options_state_from_json(chosen, "options").friction_model, physics::FrictionModel::frictionless);
  chosen["friction_model"] = "sticky";
  try {
    picking_options_state_from_json(chosen, "options");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "options.friction_model");
  }
  Json bad = step;
  bad["push"]["length"] = 0.0;
  try {
    step_from_json(bad, "step");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "step.push.length");
  }
  bad = j;
  bad["options"]["push"]["speed_mps"] = "fast";
  try {
    picker_state_from_json(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "options.push.speed_mps");
  }
  // with a robot the push also comes as poses in its base frame, which read back.
  pick::PickingOptions with_robot = o;
  with_robot.robot = options().robot;
  pick::Picker r(with_robot);
  const std::optional<pick::Step> rs = r.next(apart);
  ASSERT_TRUE(rs && rs->push && rs->robot_push);
  const Json rstep = step_to_json(*rs);
  EXPECT_TRUE(rstep.contains("push_start_pose") && rstep.contains("push_move"));
  EXPECT_EQ(step_to_json(step_from_json(parse_json(rstep.dump(), "step"))), rstep);
  const Json rstate = picker_state_to_json(r.state());
  EXPECT_EQ(picker_state_to_json(picker_state_from_json(parse_json(rstate.dump(), "s"))), rstate);
  // the push reported as a robot says it, done: made, nothing picked.
  p.report(*s, pick::StepReport::success());
  const std::optional<pick::Step> next = p.next(apart);
  ASSERT_FALSE(p.attempts().empty());
  EXPECT_EQ(p.attempts().front().execution.outcome, physics::AttemptOutcome::pushed);
  EXPECT_EQ(p.metrics().pushes, 1u);
  EXPECT_EQ(p.metrics().attempts, 0u);
}

TEST(PickerJson, Reports) {
  EXPECT_EQ(parse_report("failed", "--report").execution.outcome, physics::AttemptOutcome::missed);
  const pick::StepReport picked = parse_report("picked:a,b", "--report");
  EXPECT_EQ(picked.execution.outcome, physics::AttemptOutcome::picked);
  EXPECT_EQ(picked.execution.picked, (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(parse_report("picked", "--report").picked_known);
  for (const char* bad : {"", "picked:", "ok", "picked:a,a", "Failed"}) {
    try {
      parse_report(bad, "--report");
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "--report");
    }
  }
}

}  // namespace
}  // namespace mog::io
