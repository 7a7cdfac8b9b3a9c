#include "mog/physics/mujoco_simulator.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <shared_mutex>
#include <stdexcept>

#include "mog/geom/antipodal.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "mog/model/enum_names.hpp"
#include "mujoco_world.hpp"

namespace mog::physics {

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::success: return "success";
    case Verdict::failure: return "failure";
    case Verdict::inconclusive: return "inconclusive";
  }
  return "unknown";
}

namespace {

constexpr std::array<model::EnumName<SuccessCriterion>, 4> kCriterionNames{
    {{SuccessCriterion::lift, "lift"},
     {SuccessCriterion::gap, "gap"},
     {SuccessCriterion::lift_frictionless, "lift-frictionless"},
     {SuccessCriterion::lift_frictional, "lift-frictional"}}};

constexpr std::array<model::EnumName<FrictionModel>, 2> kFrictionModelNames{
    {{FrictionModel::frictionless, "frictionless"}, {FrictionModel::frictional, "frictional"}}};

}  // namespace

std::string_view to_string(SuccessCriterion c) { return model::name_of(kCriterionNames, c); }

std::optional<SuccessCriterion> parse_criterion(std::string_view text) { return model::value_of(kCriterionNames, text); }

std::string criterion_names() { return model::names_of(kCriterionNames); }

std::string_view to_string(FrictionModel m) { return model::name_of(kFrictionModelNames, m); }

std::optional<FrictionModel> parse_friction_model(std::string_view text) { return model::value_of(kFrictionModelNames, text); }

std::string friction_model_names() { return model::names_of(kFrictionModelNames); }

PhysicsOptions with_friction_model(PhysicsOptions physics, FrictionModel model) {
  if (model == FrictionModel::frictional) {
    physics.criterion = SuccessCriterion::lift_frictional;
    physics.object_friction = kFrictionEstimate;
    physics.object_lift_friction = kFrictionEstimate;
  }
  return physics;
}

PhysicsOptions reference_physics_options() {
  PhysicsOptions o;
  o.criterion = SuccessCriterion::gap;
  o.timestep_s = 0.001;
  o.object_mass_kg = 2.0;
  o.jaw_mass_kg = 1000.0;
  o.jaw_friction = 0.4;
  o.table_friction = 0.05;
  // between objects only: jaw and table contacts take the jaws' and the table's friction
  // by geom priority (docs/physics.md).
  o.object_friction = 0.01;
  o.damped_jaws = false;
  o.preposition_clearance_m = 1.0;  // more than any stroke: the jaws start open
  o.fixed_close_duration_s = 3.0;
  o.stop_on_escape = false;
  // the script's hollow frames: they change 3 of 517 verdicts, all on admissible
  // candidates (docs/physics.md).
  o.hollow_objects = true;
  return o;
}

std::optional<PhysicsOptions> physics_preset(std::string_view name) {
  if (name == "mog") return PhysicsOptions{};
  if (name == "reference") return reference_physics_options();
  return std::nullopt;
}

namespace {

class MujocoSimulator final : public GraspSimulator {
 public:
  MujocoSimulator(const model::Scene& scene, const PhysicsOptions& options, std::span<const geom::Vec2> focus_W)
      : world_(scene, options, focus_W) {}

  const PhysicsOptions& options() const override { return world_.options(); }

  SimulationResult simulate(const grasp::Grasp& g, std::span<const std::size_t> group, bool record) const override;
  SimulationResult rest(double duration_s) const override;

 private:
  detail::MujocoWorld world_;
};

SimulationResult MujocoSimulator::simulate(const grasp::Grasp& g, std::span<const std::size_t> group,
                                           bool record_frames) const {
  const auto wall_start = std::chrono::steady_clock::now();
  const PhysicsOptions& o = world_.options();
  const model::Scene& scene = world_.scene();
  const model::Gripper& gr = scene.gripper();
  if (group.empty()) throw std::invalid_argument("simulate: the group is empty");
  for (const std::size_t i : group) {
    if (i >= scene.size()) throw std::invalid_argument("simulate: group index " + std::to_string(i) + " is not in the scene");
  }
  SimulationResult r;
  r.criterion = o.criterion;
  for (const model::SceneObject& obj : scene.objects()) r.final_poses.push_back(obj.pose());
  r.final_tilt_rad.assign(scene.size(), 0.0);
  double smallest = std::numeric_limits<double>::infinity();
  for (const std::size_t i : group) {
    const double d = geom::min_final_diameter(scene.object(i).shape().footprint);
    r.h_fmin_m += d;
    smallest = std::min(smallest, d);
  }
  const auto finish = [&](Verdict v, Failure failure) {
    r.verdict = v;
    r.set_failure(std::move(failure));
    r.timing.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return r;
  };
  if (!world_.loaded()) return finish(Verdict::inconclusive, Failure::with_detail(FailureKind::model_error, world_.load_error()));
  const grasp::ConditionResult open = world_.all_objects().evaluate(g);
  if (open.collision) {
    const std::vector<std::size_t> hit = world_.all_objects().colliding_objects(g);
    return finish(Verdict::failure, Failure::of(FailureKind::jaws_land, scene.object(hit.front()).id()));
  }
  for (const std::size_t i : group) {
    if (world_.model_index(i) < 0) return finish(Verdict::failure, Failure::of(FailureKind::out_of_reach, scene.object(i).id()));
  }
  // an object left out of the model but within the gripper's reach would be a ghost.
  const double reach = grasp::gripper_reach(gr);
  for (std::size_t i = 0; i < scene.size(); ++i) {
    if (world_.model_index(i) < 0 && geom::distance(scene.object(i).footprint().vertices(), geom::Vec2{g.x, g.y}) <= reach) {
      return finish(Verdict::inconclusive, Failure::of(FailureKind::left_out, scene.object(i).id()));
    }
  }

  const std::shared_lock<std::shared_mutex> engine(detail::engine_mutex());
  detail::thread_warnings() = {};
  detail::Run run;
  Verdict verdict = Verdict::inconclusive;
  Failure failure;
  bool closed = false;
  const Failure broke = detail::guarded([&] {
    world_.start(run, g, open, record_frames, r);
    // criteria that fail an escaped object may stop once one has escaped. An object that
    // was never between the jaws is the area condition's case, which the planner's filter
    // decides: the simulator does not take the filter over, so it closes to rest then.
    std::vector<std::size_t> watched;
    if (o.stop_on_escape && o.criterion != SuccessCriterion::lift_frictionless && o.fixed_close_duration_s <= 0.0) watched = world_.between_jaws(run, group);
    if (o.fixed_close_duration_s > 0.0) {
      world_.wait(run, world_.close_model(), o.fixed_close_duration_s, detail::kClosePhase);
    } else {
      // criterion lift fails a gap below h_fmin - line_tolerance at rest; one that has
      // stayed well below it for a while is taken as that failure (the gap then is below
      // it too).
      const bool narrow_stop = o.criterion == SuccessCriterion::lift && o.line_stop_window_s > 0.0;
      world_.close(run, watched, r.h_fmin_m - o.line_tolerance_m - o.line_stop_margin_m,
                   narrow_stop ? o.line_stop_window_s : 0.0);
    }
    closed = true;
    r.final_gap_m = world_.gap(run);
    const std::string escaped = world_.escaped(run, group);
    r.gap_criterion_met = escaped.empty() && r.final_gap_m >= r.h_fmin_m - 0.5 * smallest;

    // lifts in model m; the first group object left behind, or empty.
    const auto lift = [&](const mjModel* m) {
      const std::vector<double> z0 = world_.heights(run);
      const double rise = world_.lift(run, m, o.lift_height_m, o.lift_duration_s, o.hold_duration_s, o.kinematic_lift);
      r.held = world_.risen(run, rise, z0);
      for (const std::size_t i : group) {
        if (std::find(r.held.begin(), r.held.end(), i) == r.held.end()) return scene.object(i).id();
      }
      return std::string();
    };

    switch (o.criterion) {
      case SuccessCriterion::gap:
        verdict = r.gap_criterion_met ? Verdict::success : Verdict::failure;
        if (!escaped.empty()) {
          failure = Failure::of(FailureKind::escaped, escaped);
        } else if (verdict == Verdict::failure) {
          failure = Failure::short_gap(FailureKind::gap_too_small, r.final_gap_m, r.h_fmin_m - 0.5 * smallest);
        }
        break;
      case SuccessCriterion::lift:
      case SuccessCriterion::lift_frictional:  // as lift, with no line equilibrium required
        if (!escaped.empty()) {
          verdict = Verdict::failure;
          failure = Failure::of(FailureKind::escaped, escaped);
        } else if (o.criterion == SuccessCriterion::lift && r.final_gap_m < r.h_fmin_m - o.line_tolerance_m) {
          verdict = Verdict::failure;
          failure = Failure::short_gap(FailureKind::not_in_line, r.final_gap_m, r.h_fmin_m);
        } else {
          const std::string dropped = lift(world_.lift_model());
          verdict = dropped.empty() ? Verdict::success : Verdict::failure;
          if (!dropped.empty()) failure = Failure::of(FailureKind::not_lifted, dropped);
        }
        break;
      case SuccessCriterion::lift_frictionless: {
        const std::string dropped = lift(world_.frictionless_lift_model());
        verdict = dropped.empty() ? Verdict::success : Verdict::failure;
        if (!dropped.empty()) failure = Failure::of(FailureKind::not_lifted, dropped);
        break;
      }
    }
  });
  if (broke.kind != FailureKind::none) {
    verdict = Verdict::inconclusive;
    failure = broke;
  }
  if (!run.data) return finish(verdict, std::move(failure));
  if (!closed) r.final_gap_m = world_.gap(run);
  mj_kinematics(world_.close_model(), run.data.get());  // positions of the final state, not of the last step's start
  world_.store_final_state(run);
  world_.finish(run);
  return finish(verdict, std::move(failure));
}

SimulationResult MujocoSimulator::rest(double duration_s) const {
  const auto wall_start = std::chrono::steady_clock::now();
  SimulationResult r;
  r.criterion = world_.options().criterion;
  r.verdict = Verdict::inconclusive;
  if (!world_.loaded()) {
    r.set_failure(Failure::with_detail(FailureKind::model_error, world_.load_error()));
    return r;
  }
  const std::shared_lock<std::shared_mutex> engine(detail::engine_mutex());
  detail::thread_warnings() = {};
  detail::Run run;
  r.set_failure(detail::guarded([&] {
    world_.start_away(run, r);
    world_.wait(run, world_.close_model(), duration_s, detail::kRestPhase);
  }));
  if (r.failure.kind == FailureKind::none) r.verdict = Verdict::success;
  if (!run.data) return r;
  mj_kinematics(world_.close_model(), run.data.get());
  world_.store_final_state(run);
  world_.finish(run);
  r.timing.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace

std::unique_ptr<GraspSimulator> make_mujoco_simulator(const model::Scene& scene, const PhysicsOptions& options,
                                                      std::span<const geom::Vec2> focus_W) {
  return std::make_unique<MujocoSimulator>(scene, options, focus_W);
}

}  // namespace mog::physics
