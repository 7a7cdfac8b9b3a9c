// Pushes that gather a cluster (the multi+push mode): their time, the candidates'
// geometry, the search's refusals, and whole runs in the MuJoCo cell where a push pays.

#include "mog/pick/push_planner.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/picker_json.hpp"
#include "mog/pick/clearing_cover.hpp"
#include "mog/pick/object_groups.hpp"
#include "mog/pick/picker.hpp"
#include "mog/pick/picking.hpp"

namespace mog::pick {
namespace {

using ::testing::ElementsAre;

constexpr double kHalf = 0.0125;  // the 25 mm cube's half side

model::SceneObject cube(const char* id, double x, double y, double yaw = 0.0) {
  return {id, *io::builtin_library().find("small_yellow_cube"), {x, y, yaw}};
}

// two cubes the gripper's 75 mm opening cannot hold together as they lie (their
// centres 67 mm apart, off every axis that spans both), close enough to push together.
model::Scene apart() { return model::Scene::make({cube("a", 0.0, 0.0), cube("b", 0.06, 0.03, 0.3)}); }

TEST(PushTime, IsTheFixedTimeAndTheLengthAtTheSpeed) {
  const PushOptions o;
  EXPECT_DOUBLE_EQ(push_time_s(o, {{0.0, 0.0}, 0.0, 0.05}), 4.0 + 0.05 / 0.1);
  PushOptions slow;
  slow.fixed_time_s = 2.0;
  slow.speed_mps = 0.05;
  EXPECT_DOUBLE_EQ(push_time_s(slow, {{0.0, 0.0}, 1.0, 0.1}), 2.0 + 2.0);
}

TEST(PushOptionsCheck, RefusesValuesOutOfRange) {
  EXPECT_NO_THROW(validate_push_options({}));
  for (const auto bad : {+[](PushOptions& o) { o.speed_mps = 0.0; }, +[](PushOptions& o) { o.fixed_time_s = -1.0; },
                         +[](PushOptions& o) { o.fixed_time_s = std::nan(""); }, +[](PushOptions& o) { o.max_candidates = 0; },
                         +[](PushOptions& o) { o.clearance_m = -0.001; }}) {
    PushOptions o;
    bad(o);
    EXPECT_THROW(validate_push_options(o), std::invalid_argument);
  }
}

TEST(PushCandidates, PushTheObjectAlongTheLineOfCentresToStopJustShortOfItsNeighbour) {
  // b 70 mm to the right of a: pushed left, from clearance behind its right face, until
  // its left face is stop_short from a's right face.
  const model::Scene s = model::Scene::make({cube("a", 0.0, 0.0), cube("b", 0.07, 0.0)});
  const PushOptions o;
  std::vector<std::size_t> pushed;
  const std::vector<physics::Push> c = push_candidates(s, {0}, o, &pushed);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_THAT(pushed, ElementsAre(1u));
  const double face = physics::push_face_offset_m(s.gripper());
  EXPECT_NEAR(c[0].start.x, 0.07 + kHalf + face + o.clearance_m, 1e-12);
  EXPECT_NEAR(c[0].start.y, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(c[0].direction_rad), std::numbers::pi, 1e-12);
  EXPECT_NEAR(c[0].length_m, o.clearance_m + (0.07 - 2 * kHalf - o.stop_short_m), 1e-12);
}

TEST(PushCandidates, NoneForObjectsAlreadyTouchingOrOutsideTheCluster) {
  const model::Scene touching = model::Scene::make({cube("a", 0.0, 0.0), cube("b", 0.0265, 0.0)});
  EXPECT_TRUE(push_candidates(touching, {0}, {}).empty());
  const model::Scene far = model::Scene::make({cube("a", 0.0, 0.0), cube("b", 0.25, 0.0)});
  EXPECT_TRUE(push_candidates(far, {0}, {}).empty());
}

TEST(PushCandidates, AtMostTheLimitNearestPushedObjectsFirst) {
  const model::Scene s = model::Scene::make(
      {cube("a", 0.0, 0.0), cube("near", 0.04, 0.0), cube("mid", 0.0, 0.05), cube("far", -0.065, 0.0)});
  PushOptions o;
  std::vector<std::size_t> pushed;
  const std::vector<physics::Push> all = push_candidates(s, {0}, o, &pushed);
  ASSERT_EQ(all.size(), pushed.size());
  EXPECT_EQ(pushed.front(), 1u);
  EXPECT_EQ(pushed.back(), 3u);
  o.max_candidates = 2;
  const std::vector<physics::Push> two = push_candidates(s, {0}, o);
  EXPECT_EQ(two, std::vector<physics::Push>(all.begin(), all.begin() + 2));
}

TEST(AxisPushCandidates, BringTheObjectOntoTheGraspsAxisJustBeyondTheGroup) {
  // a cube gripped along x at its centre, a second 60 mm above and 10 mm to the right:
  // pushed so that its centre ends on the x axis, 1 mm beyond the first cube's face.
  const model::Scene s = model::Scene::make({cube("a", 0.0, 0.0), cube("b", 0.01, 0.06)});
  const PushOptions o;
  std::vector<std::size_t> pushed;
  const std::vector<physics::Push> c = axis_push_candidates(s, {0}, {0.0, 0.0, 0.0}, o, &pushed);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_THAT(pushed, ElementsAre(1u));
  const geom::Vec2 target{kHalf + o.stop_short_m + kHalf, 0.0};
  const geom::Vec2 from{0.01, 0.06};
  const double distance = geom::norm(target - from);
  EXPECT_NEAR(c[0].length_m, o.clearance_m + distance, 1e-12);
  const geom::Vec2 d{std::cos(c[0].direction_rad), std::sin(c[0].direction_rad)};
  EXPECT_NEAR(geom::norm(from + distance * d - target), 0.0, 1e-12);
  // the pushing face starts clearance behind the cube, on the line through its centre.
  const double behind = geom::dot(from - c[0].start, d);
  EXPECT_GT(behind, physics::push_face_offset_m(s.gripper()) + o.clearance_m);
  EXPECT_NEAR(geom::norm(c[0].start + behind * d - from), 0.0, 1e-12);
  // on the other side of the grasp's centre it goes to the other end.
  const model::Scene left = model::Scene::make({cube("a", 0.0, 0.0), cube("b", -0.01, 0.06)});
  const std::vector<physics::Push> l = axis_push_candidates(left, {0}, {0.0, 0.0, 0.0}, o);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_LT(std::cos(l[0].direction_rad), 0.0);
  // three cubes side by side do not fit the 75 mm opening: no push.
  const model::Scene pair = model::Scene::make({cube("a", 0.0, 0.0), cube("a2", 0.026, 0.0), cube("b", 0.01, 0.06)});
  EXPECT_TRUE(axis_push_candidates(pair, {0, 1}, {0.013, 0.0, 0.0}, o).empty());
}

TEST(FacePushCandidates, BringTheObjectFaceOnOntoTheAxisAcrossItsNarrowSide) {
  // a cube at the origin and a 50 x 7 mm plate 60 mm away, turned 0.4 rad: it is pushed
  // onto the axis through the cube's centre along the plate's narrow direction (0.4 +
  // pi/2), to stop with its centre 1 mm + 3.5 mm beyond the cube's extent along it.
  const model::ObjectShape& plate = *io::builtin_library().find("r_1");
  const double yaw = 0.4;
  const model::Scene s = model::Scene::make({cube("a", 0.0, 0.0), {"p", plate, {0.02, 0.06, yaw}}});
  const double theta = geom::narrowest_direction(s.object(1).footprint().vertices());
  const geom::Vec2 u{std::cos(theta), std::sin(theta)};
  ASSERT_NEAR(geom::width_along(s.object(1).footprint().vertices(), u), 0.007, 1e-9);
  const PushOptions o;
  std::vector<std::size_t> pushed;
  const std::vector<physics::Push> c = face_push_candidates(s, {0}, o, &pushed);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_THAT(pushed, ElementsAre(1u));
  double hi = 0.0;
  for (const geom::Vec2 v : s.object(0).footprint().vertices()) hi = std::max(hi, geom::dot(v, u));
  const geom::Vec2 from = s.object(1).footprint().centroid();
  const double side = geom::dot(from, u) >= 0.0 ? 1.0 : -1.0;
  const geom::Vec2 target = (side * (hi + o.stop_short_m + 0.0035)) * u;
  const double distance = geom::norm(target - from);
  EXPECT_NEAR(c[0].length_m, o.clearance_m + distance, 1e-9);
  const geom::Vec2 d{std::cos(c[0].direction_rad), std::sin(c[0].direction_rad)};
  EXPECT_NEAR(geom::norm(from + distance * d - target), 0.0, 1e-9);
  // three cubes in a column already span 77 mm along the plate's narrow direction (y): it
  // would not fit beside them, so no push.
  const model::Scene column = model::Scene::make(
      {cube("a", 0.0, 0.0), cube("a2", 0.0, 0.026), cube("a3", 0.0, 0.052), {"p", plate, {0.0, 0.12, 0.0}}});
  EXPECT_TRUE(face_push_candidates(column, {0, 1, 2}, o).empty());
}

TEST(PlanPush, NoPushWhenTheGraspTakesTheWholeCluster) {
  const model::Scene s = apart();
  const PushSearch r = plan_push(s, {{0, 1}, 12.2}, {}, {}, {});
  EXPECT_FALSE(r.choice);
  EXPECT_EQ(r.candidates, 0u);
  EXPECT_EQ(r.simulated, 0u);
}

TEST(PlanPush, APushThatCannotGainIsNotMade) {
  // a row of three graspable now and a fourth cube 60 mm beyond: grasping now takes two
  // grasps (the row, then the fourth). A push could at best save one, 12.2 s, for its
  // 4.5 s; but no grasp holds four cubes, so even the table each push aims at still needs
  // two: none is simulated, and nothing is chosen.
  const model::Scene s = model::Scene::make(
      {cube("a", 0.0, 0.0), cube("b", 0.026, 0.0), cube("c", 0.052, 0.0), cube("d", 0.052, 0.06)});
  const PushSearch r = plan_push(s, {{0, 1, 2}, 12.2}, {}, {}, {});
  EXPECT_GT(r.candidates, 0u);
  EXPECT_EQ(r.not_aimed, r.candidates);
  EXPECT_EQ(r.simulated, 0u);
  EXPECT_FALSE(r.choice);
  // a push that takes as long as the grasp it could save is not even simulated.
  PushOptions long_push;
  long_push.fixed_time_s = 12.2;
  const PushSearch slow = plan_push(s, {{0, 1, 2}, 12.2}, {}, {}, long_push);
  EXPECT_GT(slow.candidates, 0u);
  EXPECT_EQ(slow.simulated, 0u);
  EXPECT_FALSE(slow.choice);
  const PushSearch two = plan_push(apart(), {{0}, 12.2}, {}, {}, long_push);
  EXPECT_EQ(two.simulated, 0u);
  EXPECT_FALSE(two.choice);
}

TEST(AimedTable, MovesThePushedObjectThePushsTravelAndNothingElse) {
  const model::Scene s = model::Scene::make({cube("a", 0.0, 0.0), cube("b", 0.10, 0.0, 0.2)});
  const PushOptions o;
  const double face = physics::push_face_offset_m(s.gripper());
  // b pushed 60 mm along +y from clearance behind its -y face.
  const physics::Push up{{0.10, -kHalf - face - o.clearance_m}, 0.5 * std::numbers::pi, 0.06};
  const std::optional<model::Scene> aimed = aimed_table(s, 1, up, o);
  ASSERT_TRUE(aimed);
  ASSERT_EQ(aimed->size(), 2u);
  EXPECT_EQ(aimed->object(0).pose(), s.object(0).pose());
  EXPECT_EQ(aimed->object(1).id(), "b");
  EXPECT_NEAR(aimed->object(1).pose().x, 0.10, 1e-12);
  EXPECT_NEAR(aimed->object(1).pose().y, 0.06 - o.clearance_m, 1e-12);
  EXPECT_DOUBLE_EQ(aimed->object(1).pose().theta, 0.2);
  // pushed 90 mm towards a, b would end inside it: the push moves a too, and only a
  // simulation can tell where.
  const physics::Push onto_a{{0.10 + kHalf + face + o.clearance_m, 0.0}, std::numbers::pi, 0.09};
  EXPECT_FALSE(aimed_table(s, 1, onto_a, o));
}

// a pair graspable now, and beside it two cubes no grasp holds together as they lie:
// grasping now leaves them to a grasp each (three in all). Pushing one of them against
// the other makes them a pair (two grasps). The group after the push is no larger than
// the group now, so a rule of picks per second (2 / 16.7 s against 2 / 12.2 s) would not
// push; the grasp it saves pays for it.
TEST(PlanPush, APushThatSavesALaterGraspIsChosenThoughTheNextGraspIsNoLarger) {
  const model::Scene s = model::Scene::make(
      {cube("a", 0.0, 0.0), cube("b", 0.030, 0.0), cube("c", 0.10, 0.0), cube("d", 0.16, 0.03, 0.3)});
  ASSERT_TRUE(plan::plan_grasp(s, {0, 1}, {}, {}).found);
  ASSERT_FALSE(plan::plan_grasp(s, {2, 3}, {}, {}).found);
  const PushSearch r = plan_push(s, {{0, 1}, 12.2}, {}, {}, {});
  ASSERT_TRUE(r.choice);
  EXPECT_EQ(r.choice->grasps_now, 3u);
  EXPECT_EQ(r.choice->grasps_after, 2u);
  EXPECT_TRUE(r.choice->pushed == 2u || r.choice->pushed == 3u);
  EXPECT_NEAR(r.choice->time_saved_s, r.choice->success_after * 12.2 - push_time_s({}, r.choice->push), 1e-12);
  EXPECT_GT(r.choice->time_saved_s, 0.0);
}

TEST(PlanPush, AnObjectAloneBeyondTheOpeningIsPushedToItsNeighbour) {
  // 90 mm apart: not one cluster of the grasp's groups (beyond the 75 mm opening), one of
  // the pushes' (within their 0.1 m reach).
  const model::Scene s = model::Scene::make({cube("a", 0.0, 0.0), cube("b", 0.09, 0.0)});
  EXPECT_THAT(push_cluster(s, {0}, {}), ElementsAre(0u, 1u));
  const PushSearch r = plan_push(s, {{0}, 12.2}, {}, {}, {});
  ASSERT_TRUE(r.choice);
  EXPECT_THAT(r.choice->group_after, ElementsAre(0u, 1u));
  EXPECT_NEAR(r.choice->push.length_m, PushOptions{}.clearance_m + 0.09 - 2 * kHalf - PushOptions{}.stop_short_m, 1e-12);
  // beyond the reach, a lone cube within the gathering reach (0.2 m) is pushed too; one
  // beyond that is not.
  const model::Scene lone = model::Scene::make({cube("a", 0.0, 0.0), cube("b", 0.15, 0.0)});
  EXPECT_THAT(push_cluster(lone, {0}, {}), ElementsAre(0u, 1u));
  const PushSearch gathered = plan_push(lone, {{0}, 12.2}, {}, {}, {});
  ASSERT_TRUE(gathered.choice);
  EXPECT_THAT(gathered.choice->group_after, ElementsAre(0u, 1u));
  PushOptions no_gathering;
  no_gathering.gather_reach_m = 0.0;
  EXPECT_THAT(push_cluster(lone, {0}, no_gathering), ElementsAre(0u));
  EXPECT_FALSE(plan_push(lone, {{0}, 12.2}, {}, {}, no_gathering).choice);
  const model::Scene far = model::Scene::make({cube("a", 0.0, 0.0), cube("b", 0.21, 0.0)});
  EXPECT_THAT(push_cluster(far, {0}, {}), ElementsAre(0u));
  EXPECT_FALSE(plan_push(far, {{0}, 12.2}, {}, {}, {}).choice);
}

TEST(PlanPush, APushThatBringsTwoObjectsIntoOneGraspIsChosen) {
  const model::Scene s = apart();
  // no grasp holds both as they lie.
  ASSERT_FALSE(plan::plan_grasp(s, {0, 1}, {}, {}).found);
  const PushSearch r = plan_push(s, {{0}, 12.2}, {}, {}, {});
  ASSERT_TRUE(r.choice);
  EXPECT_THAT(r.choice->group_after, ElementsAre(0u, 1u));
  EXPECT_EQ(r.choice->grasps_now, 2u);  // a, then b
  EXPECT_EQ(r.choice->grasps_after, 1u);
  EXPECT_NEAR(r.choice->time_saved_s, r.choice->success_after * 12.2 - push_time_s({}, r.choice->push), 1e-12);
  EXPECT_GE(r.simulated, 1u);
  EXPECT_GE(r.grasp_plans, 1u);
}

// the plant the runs below clear.
PickingResult clear(const model::Scene& table, PickMode mode) {
  const auto cell = physics::make_mujoco_cell(table);
  PickingOptions o;
  o.mode = mode;
  return run_picking(*cell, o);
}

TEST(MultiPush, PushesTwoCubesTogetherAndPicksBothInOneGrasp) {
  const PickingResult r = clear(apart(), PickMode::multi_push);
  ASSERT_EQ(r.attempts.size(), 2u);
  const AttemptRecord& push = r.attempts[0];
  ASSERT_TRUE(push.push);
  EXPECT_EQ(push.execution.outcome, physics::AttemptOutcome::pushed);
  EXPECT_THAT(push.group, ElementsAre("a", "b"));
  EXPECT_DOUBLE_EQ(push.motion_time_s, push_time_s({}, *push.push));
  EXPECT_FALSE(r.attempts[1].push);
  EXPECT_THAT(r.attempts[1].execution.picked, ::testing::UnorderedElementsAre("a", "b"));
  const PickingMetrics m = compute_metrics(r);
  EXPECT_EQ(m.attempts, 1u);
  EXPECT_EQ(m.pushes, 1u);
  EXPECT_EQ(m.successful_attempts, 1u);
  EXPECT_DOUBLE_EQ(m.success_rate_percent, 100.0);
  EXPECT_NEAR(m.push_time_s, push.planning_time_s + push.motion_time_s, 1e-12);
  EXPECT_NEAR(m.attempt_time_s, m.push_time_s + r.attempts[1].planning_time_s + r.attempts[1].motion_time_s, 1e-9);
  EXPECT_EQ(r.stop, StopReason::table_clear);
}

// After a push the next step grasps the group the push gathered, though another group
// as large and as likely comes first in the cover's order: a copy of the gathered pair
// (seen only now, as when the camera missed it), listed first.
TEST(MultiPush, AfterAPushTheNextStepGraspsTheGroupItGathered) {
  PickingOptions o;
  o.mode = PickMode::multi_push;
  Picker picker(o);
  const model::Scene before = apart();
  const std::optional<Step> push = picker.next(before);
  ASSERT_TRUE(push && push->push);
  EXPECT_THAT(push->group, ElementsAre("a", "b"));
  const auto cell = physics::make_mujoco_cell(before);
  ASSERT_EQ(cell->push(*push->push).outcome, physics::AttemptOutcome::pushed);
  picker.report(*push, StepReport::success());
  std::vector<model::SceneObject> seen;
  for (const model::SceneObject& obj : cell->table().objects()) {
    const geom::Pose2 p = obj.pose();
    seen.push_back(obj.with_pose({p.x, p.y + 0.2, p.theta}));
    seen.back() = model::SceneObject("0" + obj.id(), *io::builtin_library().find("small_yellow_cube"), seen.back().pose());
  }
  for (const model::SceneObject& obj : cell->table().objects()) seen.push_back(obj);
  const model::Scene after = model::Scene::make(std::move(seen));
  const std::vector<ScoredGroup> cover =
      fewest_grasps_cover(score_sub_groups(after, mode_planner(o), mode_planner_physics(o)));
  ASSERT_EQ(cover.size(), 2u);
  ASSERT_THAT(cover.front().group, ElementsAre(0u, 1u));  // the copy first
  // a picker resumed from its state's JSON (as `mog next` runs) does the same.
  Picker resumed = Picker::from_state(io::picker_state_from_json(io::picker_state_to_json(picker.state())));
  const std::optional<Step> next = picker.next(after);
  ASSERT_TRUE(next);
  EXPECT_FALSE(next->push);
  EXPECT_THAT(next->group, ElementsAre("a", "b"));
  const std::optional<Step> again = resumed.next(after);
  ASSERT_TRUE(again);
  EXPECT_FALSE(again->push);
  EXPECT_EQ(again->group, next->group);
  EXPECT_EQ(again->grasp, next->grasp);
}

// four cubes in a zigzag: c1 and c2 side by side (11 mm apart, the tightest pair), c0
// 15 mm beyond c1 and c3 15 mm beyond c2, on opposite sides. Largest-first and
// tightest-first takes c1 and c2 and leaves c0 and c3, 98 mm apart, to a grasp each
// (three grasps); the fewest-grasps cover takes c0 with c1 and c2 with c3 (two). No
// triple has a grasp. Pushes are off, so that the choice of groups alone decides.
TEST(MultiPush, ClearsFourCubesInTwoGraspsWhereTheTightestPairFirstNeedsThree) {
  const model::Scene row = model::Scene::make(
      {cube("c0", 0.0, 0.04), cube("c1", 0.0, 0.0), cube("c2", 0.036, 0.0), cube("c3", 0.036, -0.04)});
  std::vector<ObjectGroup> pairs;
  for (const ObjectGroup& g : create_sub_groups(row, row.gripper().opening_m, kMaxSubGroupSize, kMaxSubGroups)) {
    if (g.size() == 2) pairs.push_back(g);
  }
  ASSERT_FALSE(pairs.empty());
  EXPECT_THAT(pairs[0], ElementsAre(1u, 2u));  // the tightest pair first
  const auto cell = physics::make_mujoco_cell(row);
  PickingOptions o;
  o.mode = PickMode::multi_push;
  o.push.max_in_a_row = 0;
  const PickingResult r = run_picking(*cell, o);
  ASSERT_EQ(r.attempts.size(), 2u);
  std::set<std::vector<std::string>> picked;
  for (const AttemptRecord& a : r.attempts) {
    std::vector<std::string> ids = a.execution.picked;
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, a.group);
    picked.insert(ids);
  }
  EXPECT_THAT(picked, ElementsAre(std::vector<std::string>{"c0", "c1"}, std::vector<std::string>{"c2", "c3"}));
  EXPECT_EQ(r.stop, StopReason::table_clear);
}

// five 50 x 7 mm plates stacked 15 mm apart along y (67 mm across their faces): only a
// grasp closing along y holds them all, and none of the paper's 7 directions is within
// 12.9 degrees of it. multi+push, closing along the plates' own direction, picks all
// five in one grasp; the paper's system needs more.
TEST(MultiPush, PicksAStackOfPlatesInOneGraspAlongTheirOwnDirection) {
  const model::ObjectShape& plate = *io::builtin_library().find("r_1");
  std::vector<model::SceneObject> objects;
  for (int k = 0; k < 5; ++k) objects.emplace_back(std::string(1, static_cast<char>('a' + k)), plate, geom::Pose2{0.0, 0.015 * k, 0.0});
  const model::Scene stack = model::Scene::make(std::move(objects));
  const PickingResult r = clear(stack, PickMode::multi_push);
  ASSERT_FALSE(r.attempts.empty());
  EXPECT_FALSE(r.attempts[0].push);
  EXPECT_EQ(r.attempts[0].execution.picked.size(), 5u);
  EXPECT_NEAR(std::abs(std::cos(r.attempts[0].grasp.theta)), 0.0, 1e-9);
  EXPECT_EQ(r.stop, StopReason::table_clear);
  const PickingResult paper = clear(stack, PickMode::multi);
  EXPECT_GT(compute_metrics(paper).attempts, 1u);
}

TEST(MultiPush, ThePapersModeNeverPushes) {
  const PickingResult r = clear(apart(), PickMode::multi);
  EXPECT_EQ(r.attempts.size(), 2u);
  for (const AttemptRecord& a : r.attempts) EXPECT_FALSE(a.push);
  EXPECT_EQ(compute_metrics(r).pushes, 0u);
}

TEST(MultiPush, ARunIsTheSameForASeedWhateverTheThreads) {
  const model::Scene table = model::Scene::make(
      {cube("a", 0.0, 0.0), cube("b", 0.06, 0.03, 0.3), cube("c", -0.15, 0.1), cube("d", -0.09, 0.12, 0.5)});
  std::vector<std::vector<std::string>> runs;
  for (const std::size_t threads : {1u, 2u}) {
    const auto cell = physics::make_mujoco_cell(table);
    PickingOptions o;
    o.mode = PickMode::multi_push;
    o.planner.threads = threads;
    const PickingResult r = run_picking(*cell, o);
    std::vector<std::string> steps;
    for (const AttemptRecord& a : r.attempts) {
      std::string s = a.push ? "push " + a.pushed : "grasp";
      for (const std::string& id : a.execution.picked) s += " " + id;
      steps.push_back(s);
    }
    runs.push_back(steps);
  }
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_GE(std::count_if(runs[0].begin(), runs[0].end(), [](const std::string& s) { return s.starts_with("push"); }), 1);
}

}  // namespace
}  // namespace mog::pick
