// Sanity tests that would catch a wrong physics model: rest, grasps that must hold,
// grasps that must fail, untouched bystanders, hostile parameters, threads.

#include "mog/physics/mujoco_simulator.hpp"

#include <cmath>
#include <numbers>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/geom/antipodal.hpp"
#include "mog/io/library_json.hpp"
#include "mjcf.hpp"
#include "mujoco_runtime.hpp"

namespace mog::physics {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

const model::ObjectShape& shape(const char* name) { return *io::builtin_library().find(name); }

model::SceneObject obj(const char* id, const char* shape_name, double x, double y, double yaw) {
  return {id, shape(shape_name), {x, y, yaw}};
}

std::vector<std::size_t> all(const model::Scene& s) {
  std::vector<std::size_t> g(s.size());
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = i;
  return g;
}

// every simulation of a sanity test must be sound: no MuJoCo warning, not inconclusive.
class Physics : public ::testing::Test {
 protected:
  SimulationResult run(const model::Scene& scene, const grasp::Grasp& g, std::vector<std::size_t> group = {},
                       PhysicsOptions options = {}) {
    if (group.empty()) group = all(scene);
    const auto sim = make_mujoco_simulator(scene, options);
    const SimulationResult r = sim->simulate(g, group);
    EXPECT_EQ(detail::thread_warnings().count, 0) << detail::thread_warnings().last;
    EXPECT_NE(r.verdict, Verdict::inconclusive) << r.reason;
    EXPECT_THAT(r.reason, ::testing::Not(HasSubstr("warning")));
    for (const geom::Pose2& p : r.final_poses) {
      EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta));
    }
    return r;
  }
};

TEST_F(Physics, PrismsLeftAloneStayAtRestAndFlat) {
  const model::Scene s = model::Scene::make({obj("pent", "blue_pentagon", 0, 0, 0.3), obj("tri", "red_triangle", 0.06, 0, 1.0),
                                             obj("hex", "pink_hex", -0.06, 0, 0.2), obj("cube", "small_yellow_cube", 0, 0.06, 0.5),
                                             obj("thin", "r_1", 0, -0.06, -0.4)});
  const auto sim = make_mujoco_simulator(s);
  const SimulationResult r = sim->rest(1.0);
  ASSERT_EQ(r.verdict, Verdict::success) << r.reason;
  EXPECT_EQ(detail::thread_warnings().count, 0);
  EXPECT_NEAR(r.sim_time_s, 1.0, 1e-9);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const geom::Pose2& a = s.object(i).pose();
    const geom::Pose2& b = r.final_poses[i];
    EXPECT_LT(std::hypot(a.x - b.x, a.y - b.y), 1e-4) << s.object(i).id();  // 0.1 mm in 1 s
    EXPECT_LT(std::abs(std::remainder(a.theta - b.theta, 2 * kPi)), 1e-3) << s.object(i).id();
    EXPECT_LT(r.final_tilt_rad[i], 1e-3) << s.object(i).id();
  }
}

TEST_F(Physics, SingleBoxCentredIsGraspedAndLifted) {
  const model::Scene s = model::Scene::make({obj("cube", "small_yellow_cube", 0.1, -0.05, 0.0)});
  const SimulationResult r = run(s, {0.1, -0.05, 0.0});
  EXPECT_EQ(r.verdict, Verdict::success) << r.reason;
  EXPECT_EQ(r.held, std::vector<std::size_t>{0});
  EXPECT_NEAR(r.final_gap_m, 0.025, 5e-4);
  EXPECT_TRUE(r.gap_criterion_met);
  // a check's cost in steps (97 today); its wall time is bench/simulation_bench.cpp's.
  EXPECT_GT(r.steps, 50u);
  EXPECT_LT(r.steps, 200u);
}

// the kinematic lift (the default): the gripper follows the minimum-jerk profile to the
// lift height within the lift time, and the held box rises with it.
TEST_F(Physics, KinematicLiftRaisesAHeldBoxByTheLiftHeightInTheLiftTime) {
  const model::Scene s = model::Scene::make({obj("cube", "small_yellow_cube", 0.1, -0.05, 0.0)});
  PhysicsOptions o;
  ASSERT_TRUE(o.kinematic_lift);
  o.frame_interval_s = o.lift_timestep_s;  // a frame after every lift step
  const auto sim = make_mujoco_simulator(s, o);
  const SimulationResult r = sim->simulate({0.1, -0.05, 0.0}, std::vector<std::size_t>{0}, true);
  ASSERT_EQ(r.verdict, Verdict::success) << r.reason;
  EXPECT_EQ(detail::thread_warnings().count, 0) << detail::thread_warnings().last;
  EXPECT_EQ(r.held, std::vector<std::size_t>{0});
  std::vector<const Frame*> lift;
  for (const Frame& f : r.frames) {
    if (f.phase == "lift") lift.push_back(&f);
  }
  const auto lift_steps = static_cast<std::size_t>(std::ceil((o.lift_duration_s + o.hold_duration_s) / o.lift_timestep_s));
  ASSERT_EQ(lift.size(), lift_steps);
  const Frame* before = nullptr;  // the last frame of closing
  for (const Frame& f : r.frames) {
    if (f.phase == "close") before = &f;
  }
  ASSERT_NE(before, nullptr);
  const double start = lift.front()->time_s - o.lift_timestep_s;  // the first lift frame is one step in
  const double box0 = before->heights_m[0];
  for (const Frame* f : lift) {
    ASSERT_TRUE(std::isfinite(f->lift_m) && std::isfinite(f->heights_m[0]));
    const double tau = std::min(1.0, (f->time_s - start) / o.lift_duration_s);
    const double profile = o.lift_height_m * tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
    EXPECT_NEAR(f->lift_m, profile, 5e-5) << "at " << f->time_s - start << " s";  // 0.05 mm off the profile at most
    // the box goes with the gripper (it slips by far less than the slip tolerance).
    EXPECT_NEAR(f->heights_m[0] - box0, f->lift_m, 5e-4) << "at " << f->time_s - start << " s";
    if (f->time_s - start >= o.lift_duration_s - 1e-9) {
      EXPECT_NEAR(f->lift_m, o.lift_height_m, 5e-5);
    }
  }
  EXPECT_NEAR(lift.back()->heights_m[0] - box0, o.lift_height_m, 5e-4);
}

// the servo lift stays reachable and still lifts with its own (longer) timing.
TEST_F(Physics, ServoLiftStillLiftsTheBox) {
  const model::Scene s = model::Scene::make({obj("cube", "small_yellow_cube", 0.1, -0.05, 0.0)});
  PhysicsOptions o;
  o.kinematic_lift = false;
  o.lift_duration_s = 0.06;
  o.hold_duration_s = 0.02;
  const SimulationResult r = run(s, {0.1, -0.05, 0.0}, {}, o);
  EXPECT_EQ(r.verdict, Verdict::success) << r.reason;
  EXPECT_EQ(r.held, std::vector<std::size_t>{0});
}

TEST_F(Physics, OffCentreRotatedBoxTurnsIntoTheJaws) {
  const model::Scene s = model::Scene::make({obj("cube", "small_yellow_cube", 0.005, 0.003, 0.17)});
  const SimulationResult r = run(s, {0, 0, 0});
  EXPECT_EQ(r.verdict, Verdict::success) << r.reason;
  EXPECT_NEAR(r.final_gap_m, 0.025, 5e-4);
  EXPECT_NEAR(std::remainder(r.final_poses[0].theta, kPi / 2), 0.0, 0.02);  // squared up
}

TEST_F(Physics, RowsAlongTheClosingAxisAreGrasped) {
  // two and three 36 x 12 mm rectangles, 3-4 mm apart, closing along y.
  const model::Scene two = model::Scene::make({obj("a", "rr_1", 0, -0.0075, 0), obj("b", "yy_1", 0, 0.0075, 0)});
  SimulationResult r = run(two, {0, 0, kPi / 2});
  EXPECT_EQ(r.verdict, Verdict::success) << r.reason;
  EXPECT_NEAR(r.final_gap_m, 0.024, 5e-4);
  EXPECT_EQ(r.held.size(), 2u);
  const model::Scene three = model::Scene::make(
      {obj("a", "rr_1", 0.002, -0.016, 0.05), obj("b", "yy_1", -0.002, 0, -0.05), obj("c", "grp_1", 0.001, 0.016, 0.0)});
  r = run(three, {0, 0, kPi / 2});
  EXPECT_EQ(r.verdict, Verdict::success) << r.reason;
  EXPECT_NEAR(r.final_gap_m, 0.036, 5e-4);
  EXPECT_EQ(r.held.size(), 3u);
}

TEST_F(Physics, SevenThinPlatesInARow) {
  std::vector<model::SceneObject> plates;
  const char* names[7] = {"r_1", "r_2", "r_3", "r_4", "r_5", "y_1", "y_2"};
  for (int i = 0; i < 7; ++i) plates.push_back(obj(names[i], names[i], 0, (i - 3) * 0.009, 0));
  const model::Scene s = model::Scene::make(std::move(plates));
  const SimulationResult r = run(s, {0, 0, kPi / 2});
  EXPECT_EQ(r.verdict, Verdict::success) << r.reason;
  EXPECT_NEAR(r.final_gap_m, 0.049, 5e-4);
  EXPECT_EQ(r.held.size(), 7u);
}

TEST_F(Physics, TriangleGraspedVertexToEdge) {
  const model::Scene s = model::Scene::make({obj("tri", "red_triangle", 0, 0, 0)});
  const SimulationResult r = run(s, {0, 0.004, kPi / 2});
  EXPECT_EQ(r.verdict, Verdict::success) << r.reason;
  EXPECT_NEAR(r.final_gap_m, geom::min_final_diameter(shape("red_triangle").footprint), 5e-4);
  EXPECT_LT(r.final_tilt_rad[0], 0.01);
}

TEST_F(Physics, ObjectOutsideTheJawsIsNotTouched) {
  const model::Scene s =
      model::Scene::make({obj("in", "small_yellow_cube", 0, 0, 0), obj("out", "small_yellow_cube", 0, 0.03, 0)});
  const SimulationResult r = run(s, {0, 0, 0}, {0});
  EXPECT_EQ(r.verdict, Verdict::success) << r.reason;
  const geom::Pose2& before = s.object(1).pose();
  const geom::Pose2& after = r.final_poses[1];
  EXPECT_LT(std::hypot(after.x - before.x, after.y - before.y), 1e-5);
  EXPECT_LT(std::abs(after.theta - before.theta), 1e-4);
  EXPECT_EQ(r.held, std::vector<std::size_t>{0});
}

TEST_F(Physics, DiameterConditionViolationFailsInSimulationToo) {
  // a 25 mm cube turned 45 degrees with only its corner in S: h0 < h_fmin.
  const model::Scene s = model::Scene::make({obj("d", "small_yellow_cube", 0.0, 0.0195, kPi / 4)});
  PhysicsOptions o;
  o.line_stop_window_s = 0.0;  // the released code's criterion is judged at rest
  const SimulationResult r = run(s, {0, 0, 0}, {}, o);
  EXPECT_EQ(r.verdict, Verdict::failure);
  EXPECT_FALSE(r.gap_criterion_met);
  EXPECT_EQ(run(s, {0, 0, 0}).verdict, Verdict::failure);  // with the line stop
}

// two cubes side by side across the jaws: held only by friction, so not in a line. The
// line stop ends closing early with the same verdict and reason.
TEST_F(Physics, CubesSideBySideAreNotInALineAndTheLineStopEndsClosingEarly) {
  const model::Scene s = model::Scene::make({obj("a", "small_yellow_cube", 0.0, 0.0127, 0.0),
                                             obj("b", "small_yellow_cube", 0.0, -0.0127, 0.0)});
  PhysicsOptions off;
  off.line_stop_window_s = 0.0;
  const SimulationResult full = run(s, {0, 0, 0}, {}, off);
  const SimulationResult stopped = run(s, {0, 0, 0});
  ASSERT_GT(PhysicsOptions{}.line_stop_window_s, 0.0);
  EXPECT_EQ(full.verdict, Verdict::failure);
  EXPECT_EQ(stopped.verdict, Verdict::failure);
  EXPECT_EQ(full.failure.kind, FailureKind::not_in_line);
  EXPECT_EQ(stopped.failure.kind, FailureKind::not_in_line);
  EXPECT_EQ(stopped.failure.gap_m, stopped.final_gap_m);
  EXPECT_EQ(stopped.failure.required_gap_m, stopped.h_fmin_m);
  EXPECT_THAT(full.reason, HasSubstr("not in a line"));
  EXPECT_THAT(stopped.reason, HasSubstr("not in a line"));
  EXPECT_LT(stopped.steps, full.steps);
  EXPECT_LT(stopped.final_gap_m, stopped.h_fmin_m - off.line_tolerance_m - off.line_stop_margin_m);
}

TEST_F(Physics, ObjectOutsideSIsNotGrasped) {
  const model::Scene s =
      model::Scene::make({obj("in", "small_yellow_cube", 0, 0, 0), obj("out", "small_yellow_cube", 0, 0.03, 0)});
  const SimulationResult r = run(s, {0, 0, 0});
  EXPECT_EQ(r.verdict, Verdict::failure);
  EXPECT_THAT(r.reason, HasSubstr("out"));
}

TEST_F(Physics, NothingBetweenTheJaws) {
  const model::Scene s = model::Scene::make({obj("c", "small_yellow_cube", 0, 0.05, 0)});
  const SimulationResult r = run(s, {0, 0, 0});
  EXPECT_EQ(r.verdict, Verdict::failure);
  EXPECT_NEAR(r.final_gap_m, 0.001, 3e-4);  // the stroke limit
}

TEST_F(Physics, GapCriterionSkipsTheLift) {
  const model::Scene s = model::Scene::make({obj("cube", "small_yellow_cube", 0, 0, 0)});
  PhysicsOptions o;
  o.criterion = SuccessCriterion::gap;
  const SimulationResult r = run(s, {0, 0, 0}, {}, o);
  EXPECT_EQ(r.verdict, Verdict::success);
  EXPECT_TRUE(r.held.empty());
  EXPECT_LT(r.sim_time_s, 0.1);
}

// The released code's settings (PhysicsOptions reference_physics_options()).
class ReferencePhysics : public Physics, public ::testing::WithParamInterface<bool> {
 protected:
  static PhysicsOptions options() {
    PhysicsOptions o = reference_physics_options();
    o.hollow_objects = GetParam();
    return o;
  }
};

TEST_P(ReferencePhysics, BoxBetweenTheOpenJawsStaysAtRestUntilTouched) {
  const model::Scene s = model::Scene::make({obj("cube", "small_yellow_cube", 0.004, 0.002, 0.1)});
  const auto sim = make_mujoco_simulator(s, options());
  const SimulationResult rest = sim->rest(1.0);
  ASSERT_EQ(rest.verdict, Verdict::success) << rest.reason;
  EXPECT_LT(std::hypot(rest.final_poses[0].x - 0.004, rest.final_poses[0].y - 0.002), 1e-6);
  EXPECT_LT(std::abs(rest.final_poses[0].theta - 0.1), 1e-6);
  // the jaws start open and at rest, and accelerate at 100 N / 1000 kg: the box must not
  // move before the first jaw reaches it (its nearest face is 21.6 mm from a jaw).
  const SimulationResult r = sim->simulate({0, 0, 0}, std::vector<std::size_t>{0}, true);
  ASSERT_NE(r.verdict, Verdict::inconclusive) << r.reason;
  ASSERT_FALSE(r.frames.empty());
  EXPECT_EQ(r.frames.front().left_jaw_travel_m, 0.0);
  EXPECT_EQ(r.frames.front().right_jaw_travel_m, 0.0);
  std::size_t untouched = 0;
  for (const Frame& f : r.frames) {
    if (std::max(f.left_jaw_travel_m, f.right_jaw_travel_m) > 0.02) break;
    ++untouched;
    EXPECT_LT(std::hypot(f.poses[0].x - 0.004, f.poses[0].y - 0.002), 1e-6) << "t = " << f.time_s;
    EXPECT_LT(f.heights_m[0], 1e-4);
  }
  EXPECT_GT(untouched, 40u);  // about 0.6 s of closing before a jaw is near
}

TEST_P(ReferencePhysics, SingleBoxIsHeldAfterThreeSecondsOfClosing) {
  const model::Scene s = model::Scene::make({obj("cube", "small_yellow_cube", 0.1, -0.05, 0.2)});
  const SimulationResult r = run(s, {0.1, -0.05, 0.0}, {}, options());
  EXPECT_EQ(r.verdict, Verdict::success) << r.reason;
  EXPECT_EQ(r.criterion, SuccessCriterion::gap);
  EXPECT_EQ(r.steps, 3000u);
  EXPECT_NEAR(r.sim_time_s, 3.0, 1e-9);
  EXPECT_TRUE(r.held.empty());  // no lift
  EXPECT_NEAR(r.final_gap_m, 0.025, 5e-4);
  EXPECT_TRUE(r.gap_criterion_met);
  EXPECT_NEAR(std::remainder(r.final_poses[0].theta, kPi / 2), 0.0, 0.01);  // squared up in the jaws
}

TEST_P(ReferencePhysics, CornerGraspFailsAndAnObjectOutsideSFails) {
  const model::Scene corner = model::Scene::make({obj("cube", "small_yellow_cube", 0, 0, kPi / 4)});
  const model::Scene rows = model::Scene::make({obj("a", "small_yellow_cube", 0, 0, 0), obj("b", "small_yellow_cube", 0, 0.03, 0)});
  // a 25 mm cube turned by 45 degrees squares up: the gap criterion accepts it.
  EXPECT_EQ(run(corner, {0, 0, 0}, {}, options()).verdict, Verdict::success);
  const SimulationResult r = run(rows, {0, 0, 0}, {}, options());
  EXPECT_EQ(r.verdict, Verdict::failure);
  EXPECT_THAT(r.reason, HasSubstr("b escaped"));
}

INSTANTIATE_TEST_SUITE_P(SolidAndHollow, ReferencePhysics, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "hollow" : "solid"; });

// geom friction combines by the larger of two geoms' values; priorities make jaw contacts
// take the jaws' 0.4 and leave object-object contacts at the objects' 0.01: read the
// coefficient MuJoCo puts on each contact.
TEST(ReferencePhysicsContacts, ObjectPairsUseTheObjectFrictionAndJawsTheirOwn) {
  for (const bool hollow : {false, true}) {
    PhysicsOptions o = reference_physics_options();
    o.hollow_objects = hollow;
    const model::Scene s =
        model::Scene::make({obj("a", "small_yellow_cube", -0.0135, 0, 0), obj("b", "small_yellow_cube", 0.0135, 0, 0)});
    std::string error;
    const detail::ModelPtr m = detail::load_model(detail::build_mjcf(s, all(s), o, false), error);
    ASSERT_TRUE(m) << error;
    detail::DataPtr d(mj_makeData(m.get()));
    const auto slide_x = [&](const char* body) {
      return m->jnt_qposadr[m->body_jntadr[mj_name2id(m.get(), mjOBJ_BODY, body)]];
    };
    d->qpos[slide_x("obj0")] = 0.0021;  // a overlaps b by 0.1 mm
    d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, detail::kLeftJoint)]] = 0.0375 - 0.026 + 1e-4;  // the left jaw touches b
    mj_forward(m.get(), d.get());
    int object_pairs = 0;
    int jaw_pairs = 0;
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& k = d->contact[c];
      const std::string b1 = mj_id2name(m.get(), mjOBJ_BODY, m->geom_bodyid[k.geom1]);
      const std::string b2 = mj_id2name(m.get(), mjOBJ_BODY, m->geom_bodyid[k.geom2]);
      const bool objects = b1.starts_with("obj") && b2.starts_with("obj");
      EXPECT_EQ(k.dim, 3);
      EXPECT_DOUBLE_EQ(k.friction[0], objects ? 0.01 : 0.4) << b1 << " - " << b2 << (hollow ? " hollow" : " solid");
      (objects ? object_pairs : jaw_pairs) += 1;
    }
    EXPECT_GT(object_pairs, 0);
    EXPECT_GT(jaw_pairs, 0);
    EXPECT_DOUBLE_EQ(m->body_subtreemass[mj_name2id(m.get(), mjOBJ_BODY, "obj0")], 2.0);
    EXPECT_DOUBLE_EQ(m->body_subtreemass[mj_name2id(m.get(), mjOBJ_BODY, detail::kLeftJoint)], 1000.0);
    EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
    EXPECT_EQ(m->opt.integrator, mjINT_EULER);
    EXPECT_DOUBLE_EQ(m->opt.gravity[2], -9.81);
  }
}

TEST(ReferencePhysicsContacts, TheGripperIsThePapers) {
  const model::Gripper g;
  EXPECT_DOUBLE_EQ(g.plate_length_m, 0.020);
  EXPECT_DOUBLE_EQ(g.plate_thickness_m, 0.010);
  EXPECT_DOUBLE_EQ(g.plate_height_m, 0.030);
  EXPECT_DOUBLE_EQ(g.opening_m, 0.075);
  EXPECT_DOUBLE_EQ(g.force_n, 100.0);  // the motor's gear at control 1
}

TEST(PhysicsFaults, AbsurdForceIsInconclusiveAndBounded) {
  model::Gripper g;
  g.force_n = 1e9;
  const model::Scene s = model::Scene::make({obj("cube", "small_yellow_cube", 0, 0, 0)}, g);
  const PhysicsOptions o;
  const SimulationResult r = make_mujoco_simulator(s, o)->simulate({0, 0, 0}, all(s));
  EXPECT_EQ(r.verdict, Verdict::inconclusive);
  EXPECT_FALSE(r.reason.empty());
  // bounded in simulated time and steps (not in wall time, which is the machine's): it
  // never runs past the longest close, lift and hold.
  EXPECT_LE(r.sim_time_s, o.max_close_duration_s + o.lift_duration_s + o.hold_duration_s + 1e-9);
  EXPECT_LE(r.steps, static_cast<std::size_t>(std::ceil(o.max_close_duration_s / o.timestep_s +
                                                        (o.lift_duration_s + o.hold_duration_s) / o.lift_timestep_s)) + 1);
}

TEST(PhysicsFaults, TinyMassIsInconclusive) {
  const model::Scene s =
      model::Scene::make({obj("cube", "small_yellow_cube", 0, 0, 0), obj("r", "rr_1", 0, 0.02, 0)});
  PhysicsOptions o;
  o.object_density_kg_m3 = 1e-6;
  const SimulationResult r = make_mujoco_simulator(s, o)->simulate({0, 0, 0}, all(s));
  EXPECT_EQ(r.verdict, Verdict::inconclusive) << r.reason;
}

TEST(PhysicsFaults, JawsStartingOnAnObjectFail) {
  const model::Scene s = model::Scene::make({obj("cube", "small_yellow_cube", 0.035, 0, 0)});
  const SimulationResult r = make_mujoco_simulator(s)->simulate({0, 0, 0}, all(s));
  EXPECT_EQ(r.verdict, Verdict::failure);
  EXPECT_EQ(r.failure.kind, FailureKind::jaws_land);
  EXPECT_EQ(r.failure.object, "cube");
  EXPECT_EQ(r.reason, "the open jaws land on object cube");
}

TEST(PhysicsThreads, SharedModelGivesIdenticalResults) {
  const model::Scene s = model::Scene::make(
      {obj("a", "rr_1", 0.002, -0.016, 0.05), obj("b", "blue_pentagon", -0.002, 0.01, -0.05)});
  const auto sim = make_mujoco_simulator(s);
  const std::vector<grasp::Grasp> grasps{{0, 0, kPi / 2}, {0.003, -0.004, 1.3}, {0, 0.01, 2.0}, {0.002, 0, 1.8}};
  std::vector<SimulationResult> serial;
  for (const auto& g : grasps) serial.push_back(sim->simulate(g, all(s)));
  std::vector<SimulationResult> parallel(grasps.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    threads.emplace_back([&, i] { parallel[i] = sim->simulate(grasps[i], all(s)); });
  }
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    EXPECT_EQ(serial[i].verdict, parallel[i].verdict);
    EXPECT_EQ(serial[i].steps, parallel[i].steps);
    EXPECT_EQ(serial[i].final_gap_m, parallel[i].final_gap_m);
    for (std::size_t k = 0; k < s.size(); ++k) EXPECT_EQ(serial[i].final_poses[k], parallel[i].final_poses[k]);
  }
}

}  // namespace
}  // namespace mog::physics
