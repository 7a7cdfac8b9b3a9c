#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <shared_mutex>

#include "mog/geom/polygon_ops.hpp"
#include "mog/model/enum_names.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/observation.hpp"
#include "mog/physics/picking_cell.hpp"
#include "mjcf.hpp"
#include "mujoco_world.hpp"
#include "strprintf.hpp"

namespace mog::physics {

bool Rect::contains(geom::Vec2 p) const {
  return std::abs(p.x - center.x) <= 0.5 * size_x_m && std::abs(p.y - center.y) <= 0.5 * size_y_m;
}

PhysicsOptions default_plant_physics() {
  PhysicsOptions o;
  o.object_friction = 0.3;       // plastic on plastic, while the jaws close
  o.object_lift_friction = 0.3;  // ... and while carrying
  o.jaw_friction = 0.8;          // rubber pads on plastic
  // rows squeezed with friction leave contacts 2 mm deep at the 1 ms lift step (3 of 313
  // attempts on 20 tables); the closing step keeps them sound.
  o.lift_timestep_s = o.timestep_s;
  return o;
}

CellOptions default_cell_options() {
  CellOptions o;
  o.physics = default_plant_physics();
  return o;
}

namespace {

constexpr std::array<model::EnumName<AttemptOutcome>, 5> kOutcomeNames{{{AttemptOutcome::picked, "picked"},
                                                                        {AttemptOutcome::missed, "missed"},
                                                                        {AttemptOutcome::jaws_landed, "jaws_landed"},
                                                                        {AttemptOutcome::inconclusive, "inconclusive"},
                                                                        {AttemptOutcome::pushed, "pushed"}}};

}  // namespace

std::string_view to_string(AttemptOutcome o) { return model::name_of(kOutcomeNames, o); }

std::optional<AttemptOutcome> parse_attempt_outcome(std::string_view text) { return model::value_of(kOutcomeNames, text); }

std::string attempt_outcome_names() { return model::names_of(kOutcomeNames); }

namespace {

using detail::strprintf;

// an object on the table moved when it shifted more than 1 mm or turned more than 1 degree.
constexpr double kMovedDistance = 1e-3;
constexpr double kMovedAngle = std::numbers::pi / 180.0;
// after a push the gripper backs off this far, then rises this far (m).
constexpr double kPushBackoff = 2e-3;
constexpr double kPushRise = 0.05;
// objects left overlapping by the simulation (solver penetration, or one dropped onto
// another) are separated; beyond this the plant's state is broken.
constexpr double kMaxSeparation = 0.2;

const CellOptions& checked(const CellOptions& o) {
  const auto positive = [](double v, double max) { return std::isfinite(v) && v > 0.0 && v <= max; };
  const auto rect_ok = [&](const Rect& r) {
    return std::isfinite(r.center.x) && std::isfinite(r.center.y) && positive(r.size_x_m, 100.0) && positive(r.size_y_m, 100.0);
  };
  const bool ok = rect_ok(o.layout.table) && rect_ok(o.layout.bin) && positive(o.lift_height_m, 2.0) &&
                  positive(o.arm_speed_mps, 10.0) && positive(o.arm_acceleration_mps2, 100.0) &&
                  std::isfinite(o.hold_s) && o.hold_s >= 0.0 && o.hold_s <= 10.0 && std::isfinite(o.settle_s) &&
                  o.settle_s >= 0.0 && o.settle_s <= 10.0 && std::isfinite(o.neighbourhood_m) && o.neighbourhood_m >= 0.0 &&
                  o.neighbourhood_m <= 100.0 && positive(o.push_speed_mps, 10.0);
  if (!ok) throw std::invalid_argument("CellOptions: a size, speed or duration is out of range");
  detail::checked(o.physics);
  return o;
}

class MujocoCell final : public PickingCell {
 public:
  MujocoCell(const model::Scene& table, const CellOptions& options) : options_(checked(options)), table_(table) {
    for (std::size_t i = 0; i < table_.size(); ++i) {
      const geom::Vec2 c = table_.object(i).footprint().centroid();
      if (!options_.layout.table.contains(c)) {
        throw InputError({}, "objects[" + std::to_string(i) + "].pose",
                         "object \"" + table_.object(i).id() + "\" lies off the table (" +
                             strprintf("%.3g x %.3g m centred on (%.3g, %.3g)", options_.layout.table.size_x_m,
                                       options_.layout.table.size_y_m, options_.layout.table.center.x,
                                       options_.layout.table.center.y) +
                             ")");
      }
    }
  }

  const model::Scene& table() const override { return table_; }
  const CellOptions& options() const override { return options_; }
  Execution execute(const grasp::Grasp& g, bool record_frames) override {
    return execute_with(g, {options_.lift_height_m, options_.layout.bin.center}, record_frames);
  }
  Execution execute_with(const grasp::Grasp& g, const ArmMotion& motion, bool record_frames) override;
  Execution push(const Push& p, bool record_frames) override;

 private:
  // the table after an attempt from the final poses of its objects; fills `e`.
  void update_table(const SimulationResult& r, const std::vector<bool>& held, const std::vector<bool>& lifted, Execution& e);

  CellOptions options_;
  model::Scene table_;
};

// `e` with its failure and its wall time since `start`.
Execution finished(Execution e, Failure failure, std::chrono::steady_clock::time_point start) {
  e.set_failure(std::move(failure));
  e.timing.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return e;
}

// the run's final state into `r` and the run's data back to the pool; its steps, time and
// frames into `e`.
void end_run(const detail::MujocoWorld& world, detail::Run& run, SimulationResult& r, Execution& e) {
  if (run.data) {
    world.store_final_state(run);
    world.finish(run);
  }
  e.steps = r.steps;
  e.sim_time_s = r.sim_time_s;
  e.frames = std::move(r.frames);
}

Execution MujocoCell::execute_with(const grasp::Grasp& g, const ArmMotion& motion, bool record_frames) {
  const auto wall_start = std::chrono::steady_clock::now();
  Execution e;
  const auto done = [&](Failure failure) { return finished(std::move(e), std::move(failure), wall_start); };
  if (!std::isfinite(g.x) || !std::isfinite(g.y) || !std::isfinite(g.theta)) {
    throw std::invalid_argument("execute: the grasp must be finite");
  }
  if (!std::isfinite(motion.lift_height_m) || motion.lift_height_m <= 0.0 || motion.lift_height_m > 2.0 ||
      !std::isfinite(motion.drop_m.x) || !std::isfinite(motion.drop_m.y)) {
    throw std::invalid_argument("execute: the lift must be in (0, 2] m and the drop point finite");
  }
  if (table_.size() == 0) {
    e.outcome = AttemptOutcome::missed;
    return done(Failure::of(FailureKind::table_empty));
  }
  PhysicsOptions physics = options_.physics;
  physics.neighbourhood_m = options_.neighbourhood_m;
  const std::array<geom::Vec2, 1> focus{geom::Vec2{g.x, g.y}};
  const detail::MujocoWorld world(table_, physics, focus, true);
  e.simulated_objects = world.simulated().size();
  if (!world.loaded()) {
    e.outcome = AttemptOutcome::inconclusive;
    return done(Failure::with_detail(FailureKind::model_error, world.load_error()));
  }
  const grasp::ConditionResult open = world.all_objects().evaluate(g);
  if (open.collision) {
    e.outcome = AttemptOutcome::jaws_landed;
    return done(Failure::of(FailureKind::jaws_land, table_.object(world.all_objects().colliding_objects(g).front()).id()));
  }

  SimulationResult r;
  std::vector<bool> held(table_.size(), false);
  std::vector<bool> lifted(table_.size(), false);
  const std::shared_lock<std::shared_mutex> engine(detail::engine_mutex());
  detail::thread_warnings() = {};
  detail::Run run;
  const Failure broken = detail::guarded([&] {
    world.start(run, g, open, record_frames, r);
    world.close(run);
    const mjModel* m = world.lift_model();
    const std::vector<double> z0 = world.heights(run);
    const CellOptions& o = options_;
    const double lift_time = detail::minimum_jerk_duration(motion.lift_height_m, o.arm_speed_mps, o.arm_acceleration_mps2);
    const double rise = world.lift(run, m, motion.lift_height_m, lift_time, o.hold_s);
    for (const std::size_t i : world.risen(run, rise, z0)) lifted[i] = true;
    const geom::Vec2 to_bin = motion.drop_m - geom::Vec2{g.x, g.y};
    const double carry_time = detail::minimum_jerk_duration(geom::norm(to_bin), o.arm_speed_mps, o.arm_acceleration_mps2);
    world.carry(run, m, to_bin, carry_time, o.hold_s);
    // objects dropped on the way come to rest before the jaws open over the bin.
    world.wait(run, m, o.settle_s, detail::kSettlePhase);
    for (const std::size_t i : world.risen(run, rise, z0)) held[i] = true;
  });
  end_run(world, run, r, e);
  if (broken.kind != FailureKind::none) {
    // the real cell never breaks; a broken simulation says nothing, so nothing moves.
    e.outcome = AttemptOutcome::inconclusive;
    return done(broken);
  }
  update_table(r, held, lifted, e);
  if (!e.picked.empty()) {
    e.outcome = AttemptOutcome::picked;
    return done({});
  }
  e.outcome = AttemptOutcome::missed;
  const bool any_lifted = std::find(lifted.begin(), lifted.end(), true) != lifted.end();
  return done(Failure::of(any_lifted ? FailureKind::dropped : FailureKind::nothing_lifted));
}

Execution MujocoCell::push(const Push& p, bool record_frames) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (!std::isfinite(p.start.x) || !std::isfinite(p.start.y) || !std::isfinite(p.direction_rad) ||
      !std::isfinite(p.length_m) || p.length_m <= 0.0 || p.length_m > 1.0) {
    throw std::invalid_argument("push: the start and direction must be finite and the length in (0, 1] m");
  }
  Execution e;
  e.outcome = AttemptOutcome::pushed;  // a push picks nothing
  const auto done = [&](Failure failure) { return finished(std::move(e), std::move(failure), wall_start); };
  if (table_.size() == 0) return done({});
  const geom::Vec2 along{std::cos(p.direction_rad), std::sin(p.direction_rad)};
  // the jaws' closing axis along the push: the plates' outer face leads.
  const grasp::Grasp g = push_start_pose(p);
  model::Gripper closed = table_.gripper();
  closed.opening_m = detail::kMinGap;
  const grasp::GraspGeometry jaws = grasp::grasp_geometry(g, closed);
  for (std::size_t i = 0; i < table_.size(); ++i) {
    const auto f = table_.object(i).footprint().vertices();
    if (geom::overlaps(f, grasp::ring(jaws.left_jaw)) || geom::overlaps(f, grasp::ring(jaws.right_jaw)) ||
        geom::overlaps(f, grasp::ring(jaws.region))) {
      e.outcome = AttemptOutcome::jaws_landed;
      return done(Failure::of(FailureKind::push_lands, table_.object(i).id()));
    }
  }
  PhysicsOptions physics = options_.physics;
  physics.neighbourhood_m = options_.neighbourhood_m;
  // the objects near any point of the path are simulated.
  std::vector<geom::Vec2> focus;
  const auto pieces = static_cast<std::size_t>(std::ceil(p.length_m / std::max(0.01, 0.5 * options_.neighbourhood_m)));
  for (std::size_t k = 0; k <= pieces; ++k) {
    focus.push_back(p.start + (p.length_m * static_cast<double>(k) / static_cast<double>(pieces)) * along);
  }
  const detail::MujocoWorld world(table_, physics, focus, true);
  e.simulated_objects = world.simulated().size();
  if (!world.loaded()) {
    e.outcome = AttemptOutcome::inconclusive;
    return done(Failure::with_detail(FailureKind::model_error, world.load_error()));
  }
  grasp::ConditionResult at_stop;  // the jaws start closed, at their stops
  at_stop.b_left = std::numeric_limits<double>::infinity();
  at_stop.b_right = std::numeric_limits<double>::infinity();
  SimulationResult r;
  const std::shared_lock<std::shared_mutex> engine(detail::engine_mutex());
  detail::thread_warnings() = {};
  detail::Run run;
  const CellOptions& o = options_;
  const Failure broken = detail::guarded([&] {
    world.start(run, g, at_stop, record_frames, r);
    const mjModel* m = world.lift_model();
    world.carry(run, m, p.length_m * along, detail::minimum_jerk_duration(p.length_m, o.push_speed_mps, o.arm_acceleration_mps2), 0.0);
    // off the pushed objects before rising, so that friction on the plates lifts nothing.
    world.carry(run, m, -kPushBackoff * along, detail::minimum_jerk_duration(kPushBackoff, o.push_speed_mps, o.arm_acceleration_mps2), 0.0);
    world.lift(run, m, kPushRise, detail::minimum_jerk_duration(kPushRise, o.arm_speed_mps, o.arm_acceleration_mps2), 0.0);
    world.wait(run, m, o.settle_s, detail::kSettlePhase);
  });
  end_run(world, run, r, e);
  if (broken.kind != FailureKind::none) {
    e.outcome = AttemptOutcome::inconclusive;
    return done(broken);
  }
  update_table(r, std::vector<bool>(table_.size(), false), std::vector<bool>(table_.size(), false), e);
  return done({});
}

void MujocoCell::update_table(const SimulationResult& r, const std::vector<bool>& held, const std::vector<bool>& lifted,
                              Execution& e) {
  const CellLayout& layout = options_.layout;
  std::vector<model::SceneObject> left;
  for (std::size_t i = 0; i < table_.size(); ++i) {
    const model::SceneObject& before = table_.object(i);
    const std::string& id = before.id();
    if (held[i]) {
      e.picked.push_back(id);
      continue;
    }
    const geom::Pose2 p{r.final_poses[i].x, r.final_poses[i].y, model::wrap_angle(r.final_poses[i].theta)};
    model::SceneObject now(id, before.shape(), p);
    const geom::Vec2 c = now.footprint().centroid();
    if (layout.bin.contains(c)) {
      e.picked.push_back(id);
      continue;
    }
    if (!layout.table.contains(c)) {
      e.fell_off.push_back(id);
      continue;
    }
    if (lifted[i]) e.dropped.push_back(id);
    const geom::Pose2& q = before.pose();
    if (std::hypot(p.x - q.x, p.y - q.y) > kMovedDistance || std::abs(model::wrap_angle(p.theta - q.theta)) > kMovedAngle) {
      e.moved.push_back(id);
    }
    left.push_back(std::move(now));
  }
  model::ObservationOptions separate;
  separate.overlap_tolerance_m = kMaxSeparation;
  separate.object_sigmas = false;
  model::ResolvedObservation resolved = model::resolve_observation(std::move(left), table_.gripper(), separate);
  for (const model::PoseAdjustment& a : resolved.adjustments) e.adjusted.push_back(resolved.scene.object(a.index).id());
  e.max_adjustment_m = resolved.max_adjustment_m;
  table_ = std::move(resolved.scene);
}

}  // namespace

double push_face_offset_m(const model::Gripper& gripper) { return 0.5 * detail::kMinGap + gripper.plate_thickness_m; }

double push_jaw_travel_m(const model::Gripper& gripper) { return 0.5 * (gripper.opening_m - detail::kMinGap); }

grasp::Grasp push_start_pose(const Push& push) { return {push.start.x, push.start.y, push.direction_rad}; }

std::unique_ptr<PickingCell> make_mujoco_cell(const model::Scene& table, const CellOptions& options) {
  return std::make_unique<MujocoCell>(table, options);
}

}  // namespace mog::physics
