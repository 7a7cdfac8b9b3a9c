#pragma once
// The picking system one step at a time (paper, Alg. 1): given an observation of the
// table, the grasp to execute next; told what it did (or seeing it in the next
// observation), it remembers the groups whose grasp failed and keeps the paper's metrics.
// run_picking is its client, and so are `mog next` and Python's mog.Picker
// (docs/robot.md).

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mog/geom/pose2.hpp"
#include "mog/model/observation.hpp"
#include "mog/model/rng.hpp"
#include "mog/pick/picking.hpp"
#include "mog/pick/cell_observer.hpp"
#include "mog/pick/object_groups.hpp"
#include "mog/pick/push_planner.hpp"

namespace mog::pick {

/// One step: the grasp of one attempt, planned on an observation of the table.
struct Step {
  std::size_t attempt = 0;            ///< 1-based
  /// ids of the group the grasp was planned for, sorted; of a push, the group it gathers.
  std::vector<std::string> group;
  grasp::Grasp grasp;                 ///< table frame (m, m, rad), as planned; unused for a push
  /// multi+push: a push to make in place of a grasp (table frame), and the id it pushes.
  std::optional<physics::Push> push;
  std::string pushed;
  /// The push in the robot's base frame, when the options have a robot.
  std::optional<RobotPush> robot_push;
  /// The grasp in the robot's base frame, when the options have a robot.
  std::optional<RobotGrasp> robot;
  std::size_t groups_planned = 0;     ///< groups (or objects) the planner tried for it
  std::size_t simulations = 0;        ///< planner simulations over those
  double planning_time_s = 0.0;       ///< planning of every group tried for it
  std::size_t objects_seen = 0;       ///< objects in the observation it was planned on
};

/// What an executed step did, as the robot tells it (Picker::report).
struct StepReport {
  /// The outcome and, when something was picked, the ids that reached the bin; a
  /// simulated cell fills in the rest of what it saw.
  physics::Execution execution;
  /// False when the robot knows only that it picked something: the next observation
  /// tells which (the ids gone from the table).
  bool picked_known = true;
  /// The true table before the step: a simulated cell's, with PickingOptions::record.
  std::optional<model::Scene> table;
  /// A simulated cell's RGB-D camera: what perception made of the step's frame, and with
  /// record the estimate drawn over it (PNG bytes).
  std::optional<PerceptionReport> perception;
  std::vector<std::uint8_t> overlay_png;
  /// Ids in execution.picked that were not on the table the step was planned on: a
  /// simulated cell knows its true table, and its RGB-D camera can miss an object that a
  /// grasp then lifts with its group. Any other id that was not planned is refused.
  std::vector<std::string> unseen;

  /// These objects reached the bin (none: the step failed).
  static StepReport picked(std::vector<std::string> ids);
  /// Something reached the bin; the next observation tells what.
  static StepReport success();
  /// Nothing reached the bin.
  static StepReport failed();
};

/// How far the step waiting for its outcome has been reported.
enum class PendingReport : std::uint8_t {
  none,     ///< not at all: the next observation tells what it did
  success,  ///< a success whose picked ids the next observation tells
};

/// Everything a Picker knows between two steps; what `mog next` keeps in its state file
/// (io/picker_json.hpp). Poses are in the table frame.
struct PickerState {
  PickingOptions options;                          ///< fixed when the run starts (its robot too)
  model::Rng::State draws{};                       ///< the single mode's random stream
  bool started = false;                            ///< an observation has been given
  std::vector<std::string> on_table;               ///< ids of the last observation
  /// The observation the last grasp was planned on (id -> pose): what a change of the
  /// table is measured from.
  std::map<std::string, geom::Pose2> last_planned;
  /// Groups (sorted ids) whose grasp failed since the table last changed.
  std::set<std::vector<std::string>> failed;
  PickingResult result;                            ///< the attempts settled so far and the last stop
  bool stopped = false;                            ///< the last next() gave no step (result.stop says why)
  std::optional<AttemptRecord> pending;            ///< the step given and not yet settled
  PendingReport pending_report = PendingReport::none;
};

/// The picking system as a state machine; not thread-safe.
class Picker {
 public:
  /// A new run. Throws std::invalid_argument for options out of range (as run_picking)
  /// and InputError (source "robot") for an invalid robot.
  explicit Picker(const PickingOptions& options);
  /// Resumes a run at a state from state(); the same checks.
  static Picker from_state(PickerState state);

  /// Alg. 1's next step on an observation: first settles a step still waiting for its
  /// outcome by what the observation shows (the objects gone from the table were picked;
  /// none gone: it failed); then no step when the table is clear or the attempt or time
  /// limit is reached; else the ranked groups (or, single mode, the objects in a random
  /// order) are planned in turn, skipping those whose grasp failed on this table, and the
  /// first grasp found is the step. The step waits for report() or the next observation.
  /// No step: stop_reason() and result() say why.
  std::optional<Step> next(const model::ResolvedObservation& seen);
  /// An observation that needed no resolution.
  std::optional<Step> next(const model::Scene& seen);

  /// What the waiting step did. Throws InputError (source "report") when no step waits,
  /// `step` is not the one waiting, it was reported already, or a picked id was not in the
  /// observation it was planned on.
  void report(const Step& step, StepReport outcome);

  /// Records that the camera gave no observation (`detail` says why): the run's stop,
  /// unless the attempt or time limit had stopped it first.
  void observation_failed(const std::string& detail);

  /// The attempt or time limit is reached: no observation can give a step.
  [[nodiscard]] bool at_limit() const;
  /// The step waiting for its outcome, if any.
  [[nodiscard]] std::optional<Step> pending() const;
  /// The attempts settled so far, in order.
  [[nodiscard]] const std::vector<AttemptRecord>& attempts() const { return state_.result.attempts; }
  /// The run so far: settled attempts, picked and lost ids, the last stop (when the last
  /// next() gave no step), the objects of the last observation as objects_left; no wall
  /// time.
  [[nodiscard]] PickingResult result() const;
  [[nodiscard]] PickingMetrics metrics() const { return compute_metrics(state_.result); }
  [[nodiscard]] const PickingOptions& options() const { return state_.options; }
  [[nodiscard]] const PickerState& state() const { return state_; }

 private:
  struct Resume {};
  Picker(Resume, PickerState state);
  void settle(AttemptRecord a);
  void settle_pending(const model::Scene& seen);
  std::optional<Step> stop(StopReason reason, std::string detail);
  // multi+push: the push to make before `grasp`, planned for `group` with `planner` and
  // `physics` (the mode's), if one pays; adds its search's planning to `a`.
  std::optional<PushChoice> push_first(const model::Scene& seen, const ObjectGroup& group, const grasp::Grasp& grasp,
                                       const plan::PlannerOptions& planner, const physics::PhysicsOptions& physics,
                                       AttemptRecord& a) const;

  PickerState state_;
  model::Rng draws_;
};

/// The step of an attempt record (its planned part).
Step step_of(const AttemptRecord& a);

/// The objects left and what was lost, in words, appended to a stop's detail:
/// "; left on the table: a, b" and "; fell off the table: c".
std::string end_detail(const std::vector<std::string>& objects_left, const std::vector<std::string>& fell_off);

}  // namespace mog::pick
