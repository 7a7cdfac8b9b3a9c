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

}  // namespace
}  // namespace mog::physics
