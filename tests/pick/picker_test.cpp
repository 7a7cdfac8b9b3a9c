// The picking system one step at a time: a Picker driven by hand gives run_picking's run,
// learns unreported outcomes from the next observation, refuses wrong reports, and, with
// a robot, gives steps in the robot's frame that the simulated cell executes.

#include "mog/io/timing_json.hpp"
#include "mog/pick/picker.hpp"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/pick_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/pick/cell.hpp"
#include "mog/pick/simulated_cell.hpp"

namespace mog::pick {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

model::SceneObject obj(const char* id, const char* shape, double x, double y, double yaw) {
  return {id, *io::builtin_library().find(shape), {x, y, yaw}};
}

// two rows far apart and a lone cube.
model::Scene table() {
  return model::Scene::make({obj("a1", "rr_1", 0.0, -0.0065, 0.0), obj("a2", "yy_1", 0.0, 0.0065, 0.0),
                             obj("b1", "r_1", 0.15, -0.0045, 0.0), obj("b2", "y_1", 0.15, 0.0045, 0.0),
                             obj("b3", "gr_1", 0.15, 0.0135, 0.0), obj("cube", "small_yellow_cube", -0.15, 0.05, 0.3)});
}

// a robot that sees exactly and picks every object reaching into the grasp's region S,
// or nothing when `fail` holds; its own table is the truth.
class ScriptedRobot final : public Cell {
 public:
  explicit ScriptedRobot(model::Scene t, bool fail = false) : table_(std::move(t)), fail_(fail) {}
  model::ResolvedObservation observe() override { return {table_, {}, {}, 0.0, 0}; }
  std::optional<StepReport> execute(const Step& step) override {
    const grasp::GraspGeometry geo = grasp::grasp_geometry(step.grasp, table_.gripper());
    std::vector<model::SceneObject> left;
    std::vector<std::string> picked;
    for (const model::SceneObject& o : table_.objects()) {
      const bool in_s = geom::intersection_area(o.footprint().vertices(), grasp::ring(geo.region)) > 1e-9;
      if (in_s && !fail_) {
        picked.push_back(o.id());
      } else {
        left.push_back(o);
      }
    }
    table_ = model::Scene::make(std::move(left), table_.gripper());
    return StepReport::picked(picked);
  }
  model::Scene table_;
  bool fail_;
};

// a UR5 base behind the table's -y edge, turned by 0.3 rad.
Robot robot() {
  const double c = std::cos(0.3), s = std::sin(0.3);
  Robot r;
  r.base_from_table = model::inverse_rigid({c, -s, 0.0, 0.05, s, c, 0.0, -0.55, 0.0, 0.0, 1.0, -0.02, 0.0, 0.0, 0.0, 1.0});
  return r;
}

// a run without its timings, for comparisons.
io::Json untimed(const PickingResult& r) {
  return io::without_timing(io::picking_to_json(r));
}

TEST(Picker, DrivenByHandGivesRunPickingsRun) {
  const model::Scene truth = model::Scene::make({obj("a", "rr_1", 0.0, -0.0065, 0.02), obj("b", "yy_1", 0.0, 0.0065, -0.02),
                                                 obj("c", "blue_pentagon", 0.12, 0.05, 0.4)});
  PickingOptions o;
  o.camera.noise = {0.0005, 0.005};
  o.camera.resolve = camera_observation_options(o.camera.noise);
  o.seed = 4;
  const auto plant1 = physics::make_mujoco_cell(truth);
  const PickingResult loop = run_picking(*plant1, o);

  const auto plant2 = physics::make_mujoco_cell(truth);
  SimulatedCell cell(*plant2, o);
  Picker picker(o);
  while (const std::optional<Step> step = picker.next(cell.observe())) {
    EXPECT_EQ(picker.pending()->attempt, step->attempt);
    picker.report(*step, *cell.execute(*step));
  }
  const PickingResult by_hand = picker.result();
  EXPECT_EQ(untimed(by_hand), untimed(loop));
  EXPECT_EQ(loop.stop, StopReason::table_clear) << loop.stop_detail;
  EXPECT_EQ(compute_metrics(by_hand).objects_picked, 3u);
}

TEST(Picker, AnUnreportedStepIsSettledByTheNextObservation) {
  ScriptedRobot cell(table());
  Picker picker(PickingOptions{});
  const std::optional<Step> first = picker.next(cell.observe());
  ASSERT_TRUE(first);
  EXPECT_THAT(first->group, ElementsAre("b1", "b2", "b3"));
  cell.execute(*first);  // not reported
  EXPECT_TRUE(picker.attempts().empty());
  const std::optional<Step> second = picker.next(cell.observe());
  ASSERT_EQ(picker.attempts().size(), 1u);
  const AttemptRecord& a = picker.attempts().front();
  EXPECT_EQ(a.execution.outcome, physics::AttemptOutcome::picked);
  EXPECT_THAT(a.execution.picked, ElementsAre("b1", "b2", "b3"));  // those gone from the table
  EXPECT_EQ(a.objects_after, 3u);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->attempt, 2u);
}

TEST(Picker, AnUnchangedTableAfterAStepMeansItFailed) {
  ScriptedRobot cell(table(), true);
  Picker picker(PickingOptions{});
  std::vector<std::vector<std::string>> groups;
  while (const std::optional<Step> step = picker.next(cell.observe())) {
    groups.push_back(step->group);
    cell.execute(*step);  // nothing moves; nobody reports
  }
  // every group tried once, none again on the unchanged table.
  ASSERT_GE(groups.size(), 3u);
  std::vector<std::vector<std::string>> sorted = groups;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
  const PickingResult r = picker.result();
  EXPECT_EQ(r.stop, StopReason::no_grasp) << r.stop_detail;
  EXPECT_THAT(r.stop_detail, HasSubstr("skipped"));
  for (const AttemptRecord& a : r.attempts) EXPECT_EQ(a.execution.outcome, physics::AttemptOutcome::missed);
  EXPECT_EQ(r.objects_left.size(), 6u);
}

TEST(Picker, ASuccessWithoutIdsTakesThemFromTheNextObservation) {
  ScriptedRobot cell(table());
  Picker picker(PickingOptions{});
  const std::optional<Step> step = picker.next(cell.observe());
  ASSERT_TRUE(step);
  cell.execute(*step);
  picker.report(*step, StepReport::success());
  EXPECT_TRUE(picker.attempts().empty());
  EXPECT_THROW(picker.report(*step, StepReport::failed()), InputError);  // reported already
  picker.next(cell.observe());
  ASSERT_EQ(picker.attempts().size(), 1u);
  EXPECT_THAT(picker.attempts().front().execution.picked, ElementsAre("b1", "b2", "b3"));
  EXPECT_EQ(picker.metrics().successful_attempts, 1u);
}

TEST(Picker, WrongReportsAreRefused) {
  ScriptedRobot cell(table());
  Picker picker(PickingOptions{});
  EXPECT_THROW(picker.report(Step{}, StepReport::failed()), InputError);  // nothing waits
  const std::optional<Step> step = picker.next(cell.observe());
  ASSERT_TRUE(step);
  Step other = *step;
  other.attempt = 7;
  try {
    picker.report(other, StepReport::failed());
    FAIL() << "accepted a report of another step";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "report");
    EXPECT_THAT(e.what(), HasSubstr("attempt 7"));
  }
  try {
    picker.report(*step, StepReport::picked({"b1", "ghost"}));
    FAIL() << "accepted an id that was not on the table";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "picked");
    EXPECT_THAT(e.what(), HasSubstr("ghost"));
  }
  picker.report(*step, StepReport::picked({"b1", "b2"}));
  EXPECT_EQ(picker.attempts().front().objects_after, 4u);
}

// the robot above whose camera does not show `hidden` until it is gone: a grasp on its
// neighbours lifts it with them, as a simulated cell reports.
class HalfBlindRobot final : public Cell {
 public:
  HalfBlindRobot(model::Scene t, std::string hidden) : robot_(std::move(t)), hidden_(std::move(hidden)) {}
  model::ResolvedObservation observe() override {
    std::vector<model::SceneObject> seen;
    for (const model::SceneObject& o : robot_.table_.objects()) {
      if (o.id() != hidden_) seen.push_back(o);
    }
    return {model::Scene::make(std::move(seen), robot_.table_.gripper()), {}, {}, 0.0, 0};
  }
  std::optional<StepReport> execute(const Step& step) override {
    std::optional<StepReport> r = robot_.execute(step);
    for (const std::string& id : r->execution.picked) {
      if (id == hidden_) r->unseen.push_back(id);
    }
    return r;
  }
  ScriptedRobot robot_;
  std::string hidden_;
};

TEST(Picker, AnObjectTheCameraMissedCountsOnceAGraspLiftsIt) {
  PickingOptions o;
  o.mode = PickMode::multi;
  HalfBlindRobot cell(table(), "b2");
  Picker picker(o);
  std::optional<Step> step = picker.next(cell.observe());
  EXPECT_EQ(picker.result().objects_total, 5u);
  bool lifted = false;
  while (step) {
    const std::optional<StepReport> r = cell.execute(*step);
    lifted = lifted || !r->unseen.empty();
    picker.report(*step, *r);
    step = picker.next(cell.observe());
  }
  ASSERT_TRUE(lifted) << "no grasp lifted the hidden object";
  const PickingMetrics m = picker.metrics();
  EXPECT_EQ(m.objects_total, 6u);
  EXPECT_EQ(m.objects_picked, 6u);
  EXPECT_DOUBLE_EQ(m.picked_percent, 100.0);
  // the same id reported by a cell that does not say it was unseen is refused
  HalfBlindRobot again(table(), "b2");
  Picker strict(o);
  std::optional<Step> s = strict.next(again.observe());
  bool refused = false;
  while (s && !refused) {
    StepReport r = *again.execute(*s);
    if (!r.unseen.empty()) {
      r.unseen.clear();
      EXPECT_THROW(strict.report(*s, r), InputError);
      refused = true;
      break;
    }
    strict.report(*s, r);
    s = strict.next(again.observe());
  }
  EXPECT_TRUE(refused);
}

TEST(Picker, ResumedFromItsStateItTakesTheSameSteps) {
  PickingOptions o;
  o.mode = PickMode::single;
  o.seed = 9;
  ScriptedRobot cell(table(), true);
  Picker picker(o);
  const std::optional<Step> first = picker.next(cell.observe());
  ASSERT_TRUE(first);
  picker.report(*first, *cell.execute(*first));
  Picker resumed = Picker::from_state(picker.state());
  // the single mode's random stream goes on where it was: the same next object.
  const std::optional<Step> a = picker.next(cell.observe());
  const std::optional<Step> b = resumed.next(cell.observe());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->group, b->group);
  EXPECT_EQ(a->grasp, b->grasp);
  EXPECT_EQ(picker.state().draws, resumed.state().draws);
}

TEST(Picker, AtALimitNoObservationGivesAStep) {
  PickingOptions o;
  o.max_attempts = 1;
  ScriptedRobot cell(table(), true);
  Picker picker(o);
  const std::optional<Step> step = picker.next(cell.observe());
  ASSERT_TRUE(step);
  picker.report(*step, *cell.execute(*step));
  EXPECT_TRUE(picker.at_limit());
  // a camera that gives up at the limit: the limit stopped the run first.
  picker.observation_failed("the camera gave up");
  EXPECT_EQ(picker.result().stop, StopReason::attempt_limit);
  EXPECT_FALSE(picker.next(cell.observe()));
  EXPECT_EQ(picker.result().stop, StopReason::attempt_limit);
}

TEST(Picker, WithARobotEachStepGivesItsGraspInTheBaseFrame) {
  PickingOptions o;
  o.robot = robot();
  ScriptedRobot cell(table());
  Picker picker(o);
  const std::optional<Step> step = picker.next(cell.observe());
  ASSERT_TRUE(step && step->robot);
  const grasp::Grasp back = from_robot_frame(step->robot->grasp_pose, *o.robot);
  EXPECT_NEAR(back.x, step->grasp.x, 1e-9);
  EXPECT_NEAR(back.y, step->grasp.y, 1e-9);
  EXPECT_NEAR(std::remainder(back.theta - step->grasp.theta, std::numbers::pi), 0.0, 1e-9);
  // the TCP at the plates' lower face the planner assumed: 2 mm for these objects.
  const model::Vec3 tcp = model::transform_point(model::inverse_rigid(o.robot->base_from_table), step->robot->tcp_grasp_pose.position);
  EXPECT_NEAR(tcp.z, 0.002, 1e-12);
  EXPECT_THAT(step->robot->frame_id, "base_link");

  o.robot->reach_m = 0.1;  // the bin beyond its reach
  EXPECT_THROW(Picker{o}, InputError);
}

TEST(Picker, TheSimulatedCellExecutesWhatTheRobotIsSent) {
  const model::Scene truth = model::Scene::make({obj("a", "rr_1", 0.0, -0.0065, 0.02), obj("b", "yy_1", 0.0, 0.0065, -0.02),
                                                 obj("c", "blue_pentagon", 0.12, 0.05, 0.4)});
  PickingOptions o;
  const auto plant1 = physics::make_mujoco_cell(truth);
  const PickingResult table_frame = run_picking(*plant1, o);
  o.robot = robot();
  o.robot->neutral_yaw_rad = -1.87;  // the wrist turns by theta + pi for theta below pi / 2
  const auto plant2 = physics::make_mujoco_cell(truth);
  const PickingResult robot_frame = run_picking(*plant2, o);
  ASSERT_EQ(robot_frame.attempts.size(), table_frame.attempts.size());
  std::size_t turned = 0;  // attempts the wrist executes at theta + pi
  for (std::size_t i = 0; i < table_frame.attempts.size(); ++i) {
    const AttemptRecord& a = table_frame.attempts[i];
    const AttemptRecord& b = robot_frame.attempts[i];
    EXPECT_EQ(a.group, b.group);
    EXPECT_NEAR(a.grasp.x, b.grasp.x, 1e-9);
    EXPECT_NEAR(a.grasp.y, b.grasp.y, 1e-9);
    EXPECT_NEAR(a.grasp.theta, b.grasp.theta, 1e-9);
    EXPECT_EQ(a.execution.outcome, b.execution.outcome);
    EXPECT_EQ(a.execution.picked, b.execution.picked);
    ASSERT_TRUE(b.robot);
    if (std::abs(model::wrap_angle(b.robot->grasp_T.theta - b.grasp.theta)) > 1.0) ++turned;
  }
  EXPECT_GT(turned, 0u);
  EXPECT_EQ(robot_frame.picked, table_frame.picked);

  o.robot->bin_drop_T = {0.2, 0.0, 0.15};  // over the table, not the bin
  EXPECT_THROW(SimulatedCell(*plant2, o), InputError);
}

TEST(Picker, TheSimulatedCellExecutesThePushesTheRobotIsSent) {
  // two cubes no grasp holds together: multi+push pushes them together, then picks both.
  const model::Scene truth =
      model::Scene::make({obj("a", "small_yellow_cube", 0.0, 0.0, 0.0), obj("b", "small_yellow_cube", 0.06, 0.03, 0.3)});
  PickingOptions o;
  o.mode = PickMode::multi_push;
  const auto plant1 = physics::make_mujoco_cell(truth);
  const PickingResult table_frame = run_picking(*plant1, o);
  o.robot = robot();
  const auto plant2 = physics::make_mujoco_cell(truth);
  const PickingResult robot_frame = run_picking(*plant2, o);
  ASSERT_EQ(robot_frame.attempts.size(), table_frame.attempts.size());
  ASSERT_TRUE(robot_frame.attempts.front().push);
  for (std::size_t i = 0; i < table_frame.attempts.size(); ++i) {
    const AttemptRecord& a = table_frame.attempts[i];
    const AttemptRecord& b = robot_frame.attempts[i];
    EXPECT_EQ(a.push.has_value(), b.push.has_value());
    EXPECT_EQ(a.group, b.group);
    EXPECT_EQ(a.execution.outcome, b.execution.outcome);
    EXPECT_EQ(a.execution.picked, b.execution.picked);
    if (b.push) {
      ASSERT_TRUE(b.robot_push);
      EXPECT_FALSE(b.robot);
      EXPECT_EQ(*a.push, *b.push);
      const physics::Push sent = push_from_robot_frame(b.robot_push->push_start_pose, b.robot_push->push_end_pose, *o.robot);
      EXPECT_NEAR(sent.length_m, b.push->length_m, 1e-9);
    } else {
      EXPECT_TRUE(b.robot);
    }
  }
  EXPECT_EQ(robot_frame.picked, table_frame.picked);
}

}  // namespace
}  // namespace mog::pick
