// Sanity tests of the picking cell's plant: grasps that must pick, attempts that must
// move nothing, bystanders, the carry to the bin, the table it leaves behind.

#include "mog/physics/picking_cell.hpp"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"
#include "mog/model/input_error.hpp"
#include "mujoco_runtime.hpp"

namespace mog::physics {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::UnorderedElementsAre;

model::SceneObject obj(const char* id, const char* shape_name, double x, double y, double yaw) {
  return {id, *io::builtin_library().find(shape_name), {x, y, yaw}};
}

// every attempt of a sanity test must be sound: no MuJoCo warning, not inconclusive.
Execution run(PickingCell& cell, const grasp::Grasp& g, bool frames = false) {
  const Execution e = cell.execute(g, frames);
  EXPECT_EQ(detail::thread_warnings().count, 0) << detail::thread_warnings().last;
  EXPECT_NE(e.outcome, AttemptOutcome::inconclusive) << e.reason;
  return e;
}

TEST(PickingCell, ACubeBetweenTheJawsIsCarriedToTheBinAndLeavesTheTable) {
  const auto cell = make_mujoco_cell(model::Scene::make({obj("cube", "small_yellow_cube", 0.1, -0.05, 0.2),
                                                         obj("far", "blue_pentagon", -0.2, 0.1, 0.0)}));
  const Execution e = run(*cell, {0.1, -0.05, 0.2});
  EXPECT_EQ(e.outcome, AttemptOutcome::picked);
  EXPECT_THAT(e.picked, ElementsAre("cube"));
  EXPECT_THAT(e.dropped, IsEmpty());
  EXPECT_THAT(e.fell_off, IsEmpty());
  ASSERT_EQ(cell->table().size(), 1u);
  EXPECT_EQ(cell->table().object(0).id(), "far");
  EXPECT_EQ(cell->table().object(0).pose(), (geom::Pose2{-0.2, 0.1, 0.0}));  // out of reach: untouched
  EXPECT_EQ(e.simulated_objects, 1u);
  // lifting 10 cm and carrying about 0.36 m at 0.5 m/s takes more than a second.
  EXPECT_GT(e.sim_time_s, 1.0);
  EXPECT_LT(e.sim_time_s, 5.0);
}

TEST(PickingCell, ARowOfTwoIsPickedTogether) {
  const auto cell =
      make_mujoco_cell(model::Scene::make({obj("a", "rr_1", 0.0, -0.0065, 0.02), obj("b", "yy_1", 0.0, 0.0065, -0.02)}));
  const Execution e = run(*cell, {0.0, 0.0, 1.5707963267948966});
  EXPECT_EQ(e.outcome, AttemptOutcome::picked);
  EXPECT_THAT(e.picked, UnorderedElementsAre("a", "b"));
  EXPECT_EQ(cell->table().size(), 0u);
}

TEST(PickingCell, JawsLandingOnAnObjectMoveNothing) {
  const model::Scene table = model::Scene::make({obj("cube", "small_yellow_cube", 0.0, 0.0, 0.0),
                                                 obj("tri", "red_triangle", 0.08, 0.0, 0.3)});
  const auto cell = make_mujoco_cell(table);
  // the left jaw comes down on the cube.
  const Execution e = cell->execute({-0.05, 0.0, 0.0});
  EXPECT_EQ(e.outcome, AttemptOutcome::jaws_landed);
  EXPECT_THAT(e.reason, ::testing::HasSubstr("cube"));
  EXPECT_THAT(e.picked, IsEmpty());
  EXPECT_EQ(e.steps, 0u);
  for (std::size_t i = 0; i < table.size(); ++i) EXPECT_EQ(cell->table().object(i).pose(), table.object(i).pose());
}

TEST(PickingCell, AGraspOfNothingMissesAndMovesNothing) {
  const model::Scene table = model::Scene::make({obj("cube", "small_yellow_cube", 0.0, 0.0, 0.0)});
  const auto cell = make_mujoco_cell(table);
  const Execution e = run(*cell, {0.15, 0.1, 0.0});
  EXPECT_EQ(e.outcome, AttemptOutcome::missed);
  EXPECT_EQ(e.failure.kind, FailureKind::nothing_lifted);
  EXPECT_EQ(e.reason, "nothing was lifted");
  EXPECT_THAT(e.moved, IsEmpty());
  EXPECT_EQ(cell->table().object(0).pose(), table.object(0).pose());
}

TEST(PickingCell, FrictionHoldsAPinchTheFrictionlessPlannerWouldReject) {
  // the jaws meet 1 mm of a thin plate's tip. The planner's frictionless model cannot
  // hold it (the plate is not in a line between the jaws); the plant's rubber pads do.
  const model::Scene table = model::Scene::make({obj("plate", "r_1", 0.0, 0.0, 0.0)});
  const grasp::Grasp tip{0.034, 0.0, 1.5707963267948966};
  const auto cell = make_mujoco_cell(table);
  const Execution e = run(*cell, tip);
  EXPECT_EQ(e.outcome, AttemptOutcome::picked);
  PhysicsOptions frictionless = default_plant_physics();
  frictionless.object_friction = 0.0;
  frictionless.jaw_friction = 0.0;
  CellOptions slippery = default_cell_options();
  slippery.physics = frictionless;
  const auto ice = make_mujoco_cell(table, slippery);
  const Execution f = run(*ice, tip);
  EXPECT_EQ(f.outcome, AttemptOutcome::missed);
  ASSERT_EQ(ice->table().size(), 1u);  // left behind near where it was
  const geom::Pose2 p = ice->table().object(0).pose();
  EXPECT_LT(std::hypot(p.x, p.y), 0.03);
}

TEST(PickingCell, FramesFollowTheGripperToTheBin) {
  const auto cell = make_mujoco_cell(model::Scene::make({obj("cube", "small_yellow_cube", 0.1, -0.05, 0.0)}));
  const Execution e = run(*cell, {0.1, -0.05, 0.0}, true);
  ASSERT_GT(e.frames.size(), 20u);
  std::vector<std::string> phases;
  for (const Frame& f : e.frames) {
    if (phases.empty() || phases.back() != f.phase) phases.push_back(f.phase);
  }
  EXPECT_THAT(phases, ElementsAre("close", "lift", "carry", "settle"));
  const Frame& last = e.frames.back();
  const CellLayout layout;
  EXPECT_NEAR(0.1 + last.gripper_offset_m.x, layout.bin.center.x, 0.01);
  EXPECT_NEAR(-0.05 + last.gripper_offset_m.y, layout.bin.center.y, 0.01);
  EXPECT_GT(last.lift_m, 0.09);
  EXPECT_GT(last.heights_m[0], 0.09);  // the cube rode along
}

TEST(PickingCell, ObjectsOffTheTableAreRefused) {
  try {
    (void)make_mujoco_cell(model::Scene::make({obj("cube", "small_yellow_cube", 0.5, 0.0, 0.0)}));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "objects[0].pose");
    EXPECT_THAT(e.message(), ::testing::HasSubstr("off the table"));
  }
  CellOptions bad = default_cell_options();
  bad.arm_speed_mps = 0.0;
  EXPECT_THROW((void)make_mujoco_cell(model::Scene::make({}), bad), std::invalid_argument);
}

TEST(PickingCell, ThePlantsPhysicsDiffersFromThePlannersWhereTheWorldDoes) {
  const PhysicsOptions planner;
  const PhysicsOptions plant = default_plant_physics();
  EXPECT_EQ(planner.object_friction, 0.0);
  EXPECT_GT(plant.object_friction, 0.0);
  EXPECT_GT(plant.jaw_friction, planner.jaw_friction);
  EXPECT_EQ(plant.timestep_s, planner.timestep_s);
}

// ---- pushes ----

// the closed jaws' leading face is this far ahead of the gripper's centre: half the 1 mm
// they stay apart, and a plate.
const double kPusherFace = push_face_offset_m(model::Gripper{});

Execution run_push(PickingCell& cell, const Push& p) {
  const Execution e = cell.push(p);
  EXPECT_EQ(detail::thread_warnings().count, 0) << detail::thread_warnings().last;
  EXPECT_NE(e.outcome, AttemptOutcome::inconclusive) << e.reason;
  return e;
}

TEST(PickingCellPush, APushMovesALoneBoxByItsLengthAlongItsDirection) {
  // the 25 mm cube 1 mm ahead of the pusher's face: it travels the push's length less that
  // millimetre, straight on, in any direction.
  constexpr double kHalf = 0.0125, kGap = 0.001, kLength = 0.06;
  for (const double direction : {0.0, 1.5707963267948966, 2.5, -0.7}) {
    const geom::Vec2 u{std::cos(direction), std::sin(direction)};
    const auto cell = make_mujoco_cell(model::Scene::make({obj("cube", "small_yellow_cube", 0.0, 0.0, direction)}));
    const geom::Vec2 start = -(kHalf + kGap + kPusherFace) * u;
    const Execution e = run_push(*cell, {start, direction, kLength});
    EXPECT_EQ(e.outcome, AttemptOutcome::pushed) << direction;
    EXPECT_EQ(e.failure.kind, FailureKind::none) << e.reason;
    EXPECT_THAT(e.picked, IsEmpty());
    EXPECT_THAT(e.moved, ElementsAre("cube"));
    ASSERT_EQ(cell->table().size(), 1u);
    const geom::Pose2 q = cell->table().object(0).pose();
    const geom::Vec2 moved{q.x, q.y};
    EXPECT_NEAR(geom::dot(moved, u), kLength - kGap, 1.5e-3) << direction;
    EXPECT_NEAR(geom::cross(u, moved), 0.0, 1.5e-3) << direction;  // no drift sideways
    EXPECT_NEAR(model::wrap_angle(q.theta - direction), 0.0, 0.03) << direction;  // a square push does not turn it
  }
}

TEST(PickingCellPush, APushedBoxPushesTheOneAheadOfIt) {
  // two cubes in a line along the push, 1 mm apart: the first pushes the second, and the
  // objects beside the path stay where they are.
  const auto cell = make_mujoco_cell(model::Scene::make({obj("a", "small_yellow_cube", 0.0, 0.0, 0.0),
                                                         obj("b", "small_yellow_cube", 0.026, 0.0, 0.0),
                                                         obj("beside", "small_yellow_cube", 0.03, 0.05, 0.0)}));
  const Execution e = run_push(*cell, {{-0.0125 - 0.001 - kPusherFace, 0.0}, 0.0, 0.04});
  EXPECT_THAT(e.moved, UnorderedElementsAre("a", "b"));
  EXPECT_EQ(e.simulated_objects, 3u);
  const model::Scene& t = cell->table();
  EXPECT_NEAR(t.object(0).pose().x, 0.039, 1.5e-3);
  EXPECT_NEAR(t.object(1).pose().x, 0.026 + 0.039, 1.5e-3);
  EXPECT_EQ(t.object(2).pose(), (geom::Pose2{0.03, 0.05, 0.0}));
}

TEST(PickingCellPush, AShortPushStopsShortOfTheBoxAndMovesNothing) {
  const auto cell = make_mujoco_cell(model::Scene::make({obj("cube", "small_yellow_cube", 0.0, 0.0, 0.0)}));
  const Execution e = run_push(*cell, {{-0.0125 - 0.01 - kPusherFace, 0.0}, 0.0, 0.005});
  EXPECT_EQ(e.failure.kind, FailureKind::none);
  EXPECT_THAT(e.moved, IsEmpty());
  EXPECT_EQ(cell->table().object(0).pose(), (geom::Pose2{0.0, 0.0, 0.0}));
}

TEST(PickingCellPush, ClosedJawsThatWouldComeDownOnAnObjectMoveNothing) {
  const model::Scene table = model::Scene::make({obj("cube", "small_yellow_cube", 0.0, 0.0, 0.0)});
  const auto cell = make_mujoco_cell(table);
  const Execution e = run_push(*cell, {{0.015, 0.0}, 0.0, 0.05});  // the trailing plate on the cube
  EXPECT_EQ(e.outcome, AttemptOutcome::jaws_landed);
  EXPECT_EQ(e.failure.kind, FailureKind::push_lands);
  EXPECT_EQ(e.reason, "the closed jaws of the push land on object cube");
  EXPECT_EQ(cell->table().object(0).pose(), table.object(0).pose());
}

TEST(PickingCellPush, APushThatIsNotFiniteOrTooLongIsAProgrammingError) {
  const auto cell = make_mujoco_cell(model::Scene::make({obj("cube", "small_yellow_cube", 0.0, 0.0, 0.0)}));
  EXPECT_THROW(cell->push({{0.1, 0.1}, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(cell->push({{0.1, 0.1}, 0.0, 1.5}), std::invalid_argument);
  EXPECT_THROW(cell->push({{0.1, std::nan("")}, 0.0, 0.05}), std::invalid_argument);
}

}  // namespace
}  // namespace mog::physics
