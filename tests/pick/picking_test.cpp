// The picking loop (Alg. 1) and its single-object baseline, against a scripted cell (loop
// logic) and the MuJoCo cell (a small table cleared end to end).

#include "mog/io/timing_json.hpp"
#include "mog/pick/picking.hpp"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/pick_json.hpp"
#include "mog/pick/object_groups.hpp"

namespace mog::pick {
namespace {

const model::ObjectShape& shape(const char* name) { return *io::builtin_library().find(name); }

model::SceneObject obj(const char* id, const char* shape_name, double x, double y, double yaw) {
  return {id, shape(shape_name), {x, y, yaw}};
}

// a cell that picks every object reaching into the grasp's region S, or, when `fail` is
// set, picks nothing and moves nothing; it counts what it was asked.
class ScriptedCell final : public physics::PickingCell {
 public:
  explicit ScriptedCell(model::Scene table, bool fail = false) : table_(std::move(table)), fail_(fail) {}
  const model::Scene& table() const override { return table_; }
  const physics::CellOptions& options() const override { return options_; }
  physics::Execution execute(const grasp::Grasp& g, bool) override {
    ++executed;
    physics::Execution e;
    const grasp::GraspGeometry geo = grasp::grasp_geometry(g, table_.gripper());
    std::vector<model::SceneObject> left;
    for (const model::SceneObject& o : table_.objects()) {
      const bool in_s = geom::intersection_area(o.footprint().vertices(), grasp::ring(geo.region)) > 1e-9;
      if (in_s && !fail_) {
        e.picked.push_back(o.id());
      } else {
        left.push_back(o);
      }
    }
    e.outcome = e.picked.empty() ? physics::AttemptOutcome::missed : physics::AttemptOutcome::picked;
    if (e.picked.empty()) e.reason = "nothing was lifted";
    table_ = model::Scene::make(std::move(left), table_.gripper());
    return e;
  }
  std::size_t executed = 0;

 private:
  model::Scene table_;
  bool fail_;
  physics::CellOptions options_;
};

// two rows of the protocol far apart, and a lone cube.
model::Scene small_table() {
  return model::Scene::make({obj("a1", "rr_1", 0.0, -0.0065, 0.0), obj("a2", "yy_1", 0.0, 0.0065, 0.0),
                             obj("b1", "r_1", 0.15, -0.0045, 0.0), obj("b2", "y_1", 0.15, 0.0045, 0.0),
                             obj("b3", "gr_1", 0.15, 0.0135, 0.0), obj("cube", "small_yellow_cube", -0.15, 0.05, 0.3)});
}

// what each mode plans with: the paper's modes the options as given, multi+push the
// objects' own orientations and the frictional model unless a model is given.
TEST(Picking, EachModesPlannerAndFrictionModel) {
  PickingOptions o;
  for (const PickMode m : {PickMode::multi, PickMode::single}) {
    o.mode = m;
    EXPECT_FALSE(mode_planner(o).candidates.object_orientations);
    EXPECT_EQ(mode_friction_model(o), physics::FrictionModel::frictionless);
    EXPECT_EQ(mode_planner_physics(o).criterion, o.planner_physics.criterion);
  }
  o.mode = PickMode::multi_push;
  EXPECT_TRUE(mode_planner(o).candidates.object_orientations);
  EXPECT_EQ(mode_friction_model(o), physics::FrictionModel::frictional);
  EXPECT_EQ(mode_planner_physics(o).criterion, physics::SuccessCriterion::lift_frictional);
  EXPECT_DOUBLE_EQ(mode_planner_physics(o).object_friction, physics::kFrictionEstimate);
  o.friction_model = physics::FrictionModel::frictionless;
  EXPECT_EQ(mode_planner_physics(o).criterion, o.planner_physics.criterion);
  EXPECT_DOUBLE_EQ(mode_planner_physics(o).object_friction, o.planner_physics.object_friction);
  o.mode = PickMode::multi;
  o.friction_model = physics::FrictionModel::frictional;
  EXPECT_EQ(mode_planner_physics(o).criterion, physics::SuccessCriterion::lift_frictional);
  EXPECT_FALSE(mode_planner(o).candidates.object_orientations);
}

TEST(Picking, AnEmptyTableEndsAtOnce) {
  ScriptedCell cell(model::Scene::make({}));
  const PickingResult r = run_picking(cell, {});
  EXPECT_TRUE(r.attempts.empty());
  EXPECT_EQ(r.stop, StopReason::table_clear);
  EXPECT_EQ(cell.executed, 0u);
  const PickingMetrics m = compute_metrics(r);
  EXPECT_EQ(m.attempts, 0u);
  EXPECT_EQ(m.pph, 0.0);
  EXPECT_EQ(m.success_rate_percent, 0.0);
}

TEST(Picking, ATableWithoutAGraspStopsAndSaysWhatIsLeft) {
  // a 90 mm square cannot fit the 75 mm opening: every candidate is too wide.
  model::ObjectShape big{.name = "big", .object_class = "", .footprint = geom::ConvexPolygon::rectangle(0.09, 0.09),
                         .height_m = 0.03, .color_name = {}};
  ScriptedCell cell(model::Scene::make({model::SceneObject("big", big, {0.0, 0.0, 0.0})}));
  const PickingResult r = run_picking(cell, {});
  EXPECT_TRUE(r.attempts.empty());
  EXPECT_EQ(r.stop, StopReason::no_grasp);
  EXPECT_THAT(r.objects_left, ::testing::ElementsAre("big"));
  EXPECT_THAT(r.stop_detail, ::testing::HasSubstr("no grasp"));
  EXPECT_THAT(r.stop_detail, ::testing::HasSubstr("big"));
  EXPECT_EQ(cell.executed, 0u);
}

TEST(Picking, MultiModeTriesTheLargestGroupFirstAndClearsTheTable) {
  ScriptedCell cell(small_table());
  const PickingResult r = run_picking(cell, {});
  EXPECT_EQ(r.stop, StopReason::table_clear) << r.stop_detail;
  ASSERT_FALSE(r.attempts.empty());
  EXPECT_THAT(r.attempts.front().group, ::testing::ElementsAre("b1", "b2", "b3"));
  EXPECT_EQ(r.picked.size(), 6u);
  EXPECT_LE(r.attempts.size(), 3u);  // the row of three, the pair, the cube
  const PickingMetrics m = compute_metrics(r);
  EXPECT_DOUBLE_EQ(m.success_rate_percent, 100.0);
  EXPECT_DOUBLE_EQ(m.picked_percent, 100.0);
  EXPECT_DOUBLE_EQ(m.objects_per_successful_attempt, 6.0 / static_cast<double>(r.attempts.size()));
  // PPH is picks over the attempts' planning and motion time.
  double time = 0.0;
  for (const AttemptRecord& a : r.attempts) time += a.planning_time_s + a.motion_time_s;
  EXPECT_NEAR(m.pph, 3600.0 * 6.0 / time, 1e-9);
  EXPECT_DOUBLE_EQ(r.attempts.front().motion_time_s, 12.2);  // the default, from the paper's data
}

TEST(Picking, SingleModeNeverPlansAGroupLargerThanOne) {
  ScriptedCell cell(small_table());
  PickingOptions o;
  o.mode = PickMode::single;
  const PickingResult r = run_picking(cell, o);
  ASSERT_FALSE(r.attempts.empty());
  for (const AttemptRecord& a : r.attempts) EXPECT_EQ(a.group.size(), 1u) << a.index;
  EXPECT_EQ(r.stop, StopReason::table_clear) << r.stop_detail;
}

TEST(Picking, AFailedGraspIsNotRepeatedOnAnUnchangedTable) {
  // the cell never picks: each group is tried once, then the loop stops with no grasp.
  ScriptedCell cell(small_table(), true);
  PickingOptions o;
  o.max_attempts = 50;
  const PickingResult r = run_picking(cell, o);
  EXPECT_EQ(r.stop, StopReason::no_grasp) << r.stop_detail;
  EXPECT_THAT(r.stop_detail, ::testing::HasSubstr("skipped"));
  std::vector<std::vector<std::string>> groups;
  for (const AttemptRecord& a : r.attempts) groups.push_back(a.group);
  std::sort(groups.begin(), groups.end());
  EXPECT_EQ(std::adjacent_find(groups.begin(), groups.end()), groups.end());
  EXPECT_EQ(compute_metrics(r).success_rate_percent, 0.0);
  EXPECT_EQ(r.objects_left.size(), 6u);
}

// A row of three thin plates 1 mm apart and a lone cube, the landing limit between the
// cube's least landing risk and that of every group of the row (whose jaws come down
// next to a plate): the cube comes first although its group is the smallest; then no
// grasp is within the limit, and the group closest to free space is planned without it.
TEST(Picking, GraspsBeyondTheLandingLimitGiveWayToGroupsInFreeSpaceThenTheLimitIsLifted) {
  const model::Scene table = model::Scene::make({obj("b1", "r_1", 0.15, -0.0045, 0.0), obj("b2", "y_1", 0.15, 0.0045, 0.0),
                                                 obj("b3", "gr_1", 0.15, 0.0135, 0.0),
                                                 obj("cube", "small_yellow_cube", -0.15, 0.05, 0.3)});
  plan::PlannerOptions told;
  told.pose_sigma = model::PoseSigma{0.004, 0.05};
  told.verify_copies = 0;
  told.max_landing_risk = 1.0;
  const auto least = [&](std::vector<std::size_t> group) {
    const plan::PlanResult r = plan::plan_grasp(table, std::move(group), told);
    EXPECT_TRUE(r.least_landing_risk.has_value());
    return r.least_landing_risk.value_or(0.0);
  };
  double row = 1.0;
  for (const ObjectGroup& g : create_object_groups(table, group_radius(table.gripper()))) {
    if (g != ObjectGroup{3}) row = std::min(row, least(g));
  }
  const double cube = least({3});
  ASSERT_LT(cube, row);

  ScriptedCell cell(table);
  PickingOptions o;
  o.planner = told;
  o.planner.max_landing_risk = 0.5 * (cube + row);
  const PickingResult r = run_picking(cell, o);
  EXPECT_EQ(r.stop, StopReason::table_clear) << r.stop_detail;
  ASSERT_GE(r.attempts.size(), 2u);
  EXPECT_THAT(r.attempts.front().group, ::testing::ElementsAre("cube"));
  ASSERT_TRUE(r.attempts.front().landing_risk.has_value());
  EXPECT_LE(*r.attempts.front().landing_risk, o.planner.max_landing_risk);
  EXPECT_FALSE(r.attempts.front().landing_limit_lifted);
  const bool lifted = std::any_of(r.attempts.begin(), r.attempts.end(), [&](const AttemptRecord& a) {
    return a.landing_limit_lifted && a.landing_risk && *a.landing_risk > o.planner.max_landing_risk;
  });
  EXPECT_TRUE(lifted);
  // the attempts' log says so.
  const io::Json j = io::picking_to_json(r);
  EXPECT_TRUE(j["attempts_log"][0].contains("landing_risk"));
}

TEST(Picking, TheAttemptLimitStopsARun) {
  ScriptedCell cell(small_table(), true);
  PickingOptions o;
  o.max_attempts = 2;
  const PickingResult r = run_picking(cell, o);
  EXPECT_EQ(r.attempts.size(), 2u);
  EXPECT_EQ(r.stop, StopReason::attempt_limit);
}

TEST(Picking, PoseNoiseChangesWhatThePlannerSeesAndNotTheCell) {
  const model::Scene truth = small_table();
  ScriptedCell cell(truth, true);
  PickingOptions o;
  o.camera.noise = {0.001, 0.01};
  o.camera.resolve = camera_observation_options(o.camera.noise);
  o.max_attempts = 1;
  o.record = true;
  const PickingResult r = run_picking(cell, o);
  ASSERT_EQ(r.attempts.size(), 1u);
  const AttemptRecord& a = r.attempts.front();
  ASSERT_TRUE(a.table && a.observed);
  double moved = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_EQ(a.table->object(i).pose(), truth.object(i).pose());  // the cell's truth is untouched
    const geom::Pose2& seen = a.observed->object(*a.observed->find(truth.object(i).id())).pose();
    moved = std::max(moved, std::hypot(seen.x - truth.object(i).pose().x, seen.y - truth.object(i).pose().y));
  }
  EXPECT_GT(moved, 1e-5);
  for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_EQ(cell.table().object(i).pose(), truth.object(i).pose());
}

// the run without its timings, for comparisons.
io::Json untimed(const PickingResult& r) {
  return io::without_timing(io::picking_to_json(r));
}

TEST(Picking, TheSameSeedGivesTheSameRunWithAnyThreadCount) {
  PickingOptions o;
  o.mode = PickMode::single;
  o.camera.noise = {0.0005, 0.005};
  o.camera.resolve = camera_observation_options(o.camera.noise);
  o.seed = 11;
  ScriptedCell c1(small_table());
  const io::Json a = untimed(run_picking(c1, o));
  o.planner.threads = 3;
  ScriptedCell c2(small_table());
  EXPECT_EQ(untimed(run_picking(c2, o)), a);
  o.seed = 12;
  ScriptedCell c3(small_table());
  const io::Json c = untimed(run_picking(c3, o));
  EXPECT_NE(c["attempts_log"], a["attempts_log"]);  // another seed draws other objects
}

TEST(Picking, ThreeObjectsAreClearedInTheMuJoCoCell) {
  const model::Scene table = model::Scene::make({obj("a", "rr_1", 0.0, -0.0065, 0.02), obj("b", "yy_1", 0.0, 0.0065, -0.02),
                                                 obj("c", "blue_pentagon", 0.12, 0.05, 0.4)});
  const auto cell = physics::make_mujoco_cell(table);
  const PickingResult r = run_picking(*cell, {});
  EXPECT_EQ(r.stop, StopReason::table_clear) << r.stop_detail;
  EXPECT_THAT(r.picked, ::testing::UnorderedElementsAre("a", "b", "c"));
  ASSERT_FALSE(r.attempts.empty());
  EXPECT_EQ(r.attempts.front().group.size(), 2u);  // the pair first
  EXPECT_EQ(cell->table().size(), 0u);
  for (const AttemptRecord& a : r.attempts) EXPECT_NE(a.execution.outcome, physics::AttemptOutcome::inconclusive);
}

TEST(Picking, OptionsOutOfRangeAreProgrammingErrors) {
  ScriptedCell cell(small_table());
  PickingOptions o;
  o.max_attempts = 0;
  EXPECT_THROW(run_picking(cell, o), std::invalid_argument);
  o = {};
  o.motion_time_s = -1.0;
  EXPECT_THROW(run_picking(cell, o), std::invalid_argument);
}

}  // namespace
}  // namespace mog::pick
