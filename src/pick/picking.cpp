#include "mog/pick/picking.hpp"

#include <algorithm>
#include <array>
#include <chrono>

#include "mog/model/enum_names.hpp"
#include "mog/model/input_error.hpp"
#include "mog/pick/cell.hpp"
#include "mog/pick/picker.hpp"
#include "mog/pick/simulated_cell.hpp"

namespace mog::pick {

namespace {

constexpr std::array<model::EnumName<PickMode>, 3> kModeNames{
    {{PickMode::multi, "multi"}, {PickMode::single, "single"}, {PickMode::multi_push, "multi+push"}}};

}  // namespace

std::string_view to_string(PickMode m) { return model::name_of(kModeNames, m); }

std::optional<PickMode> parse_pick_mode(std::string_view text) { return model::value_of(kModeNames, text); }

std::string pick_mode_names() { return model::names_of(kModeNames); }

std::string_view to_string(StopReason r) {
  switch (r) {
    case StopReason::table_clear: return "table_clear";
    case StopReason::no_grasp: return "no_grasp";
    case StopReason::attempt_limit: return "attempt_limit";
    case StopReason::time_limit: return "time_limit";
    case StopReason::observation: return "observation";
  }
  return "unknown";
}

plan::PlannerOptions mode_planner(const PickingOptions& options) {
  plan::PlannerOptions p = options.planner;
  if (options.mode == PickMode::multi_push) p.candidates.object_orientations = true;
  return p;
}

physics::FrictionModel mode_friction_model(const PickingOptions& options) {
  if (options.friction_model) return *options.friction_model;
  return options.mode == PickMode::multi_push ? physics::FrictionModel::frictional : physics::FrictionModel::frictionless;
}

void check_criterion_given(const PickingOptions& options, std::span<const PickMode> modes, const std::string& criterion,
                           const std::string& frictionless) {
  for (const PickMode m : modes) {
    PickingOptions o = options;
    o.mode = m;
    if (mode_friction_model(o) == physics::FrictionModel::frictional) {
      throw InputError(criterion, {},
                       "is set by the frictional model (lift-frictional), which " + std::string(to_string(m)) +
                           " plans with here; give " + frictionless + " to plan with another criterion");
    }
  }
}

physics::PhysicsOptions mode_planner_physics(const PickingOptions& options) {
  return physics::with_friction_model(options.planner_physics, mode_friction_model(options));
}

PickingMetrics compute_metrics(const PickingResult& r) {
  PickingMetrics m;
  m.objects_total = r.objects_total;
  m.objects_picked = r.picked.size();
  double grasp_planning_s = 0.0;
  for (const AttemptRecord& a : r.attempts) {
    m.attempt_time_s += a.planning_time_s + a.motion_time_s;
    m.planning_time_total_s += a.planning_time_s;
    m.planning_time_max_s = std::max(m.planning_time_max_s, a.planning_time_s);
    if (a.push) {
      ++m.pushes;
      m.push_time_s += a.planning_time_s + a.motion_time_s;
      continue;
    }
    ++m.attempts;
    grasp_planning_s += a.planning_time_s;
    if (a.execution.outcome == physics::AttemptOutcome::picked) ++m.successful_attempts;
  }
  m.planning_time_total_s += r.final_planning_time_s;
  const auto ratio = [](double a, double b) { return b > 0.0 ? a / b : 0.0; };
  m.success_rate_percent = 100.0 * ratio(static_cast<double>(m.successful_attempts), static_cast<double>(m.attempts));
  m.picked_percent = 100.0 * ratio(static_cast<double>(m.objects_picked), static_cast<double>(m.objects_total));
  m.pph = 3600.0 * ratio(static_cast<double>(m.objects_picked), m.attempt_time_s);
  m.objects_per_successful_attempt = ratio(static_cast<double>(m.objects_picked), static_cast<double>(m.successful_attempts));
  m.planning_time_mean_s = ratio(grasp_planning_s, static_cast<double>(m.attempts));
  return m;
}

namespace {

using Clock = std::chrono::steady_clock;

// Alg. 1 between a cell and a picker: observe, step, execute, report, until no step.
void drive(Cell& cell, Picker& picker, const AttemptCallback& on_attempt) {
  std::size_t announced = 0;
  const auto announce = [&] {
    for (; announced < picker.attempts().size(); ++announced) {
      const AttemptRecord& a = picker.attempts()[announced];
      if (on_attempt) on_attempt(a, a.objects_after);
    }
  };
  for (;;) {
    std::optional<model::ResolvedObservation> obs;
    try {
      obs = cell.observe();
    } catch (const InputError& e) {
      picker.observation_failed(std::string("the camera's observations overlap beyond the tolerance: ") + e.what());
      return;
    }
    const std::optional<Step> step = picker.next(*obs);
    announce();
    if (!step) return;
    if (std::optional<StepReport> report = cell.execute(*step)) picker.report(*step, std::move(*report));
    announce();
  }
}

}  // namespace

PickingResult run_picking(Cell& cell, const PickingOptions& o, const AttemptCallback& on_attempt) {
  const auto wall_start = Clock::now();
  Picker picker(o);
  drive(cell, picker, on_attempt);
  PickingResult result = picker.result();
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

PickingResult run_picking(physics::PickingCell& cell, const PickingOptions& o, const AttemptCallback& on_attempt) {
  const auto wall_start = Clock::now();
  Picker picker(o);
  SimulatedCell sim(cell, o);
  const std::size_t total = cell.table().size();
  drive(sim, picker, on_attempt);
  PickingResult result = picker.state().result;
  // the cell's table is the truth: an RGB-D camera's estimate can miss an object or see
  // one that is not there.
  result.objects_total = total;
  // the objects left are the cell's: the camera may have given up after the last attempt.
  for (const model::SceneObject& obj : cell.table().objects()) result.objects_left.push_back(obj.id());
  result.stop_detail += end_detail(result.objects_left, result.fell_off);
  if (o.record) result.final_table = cell.table();
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

}  // namespace mog::pick
