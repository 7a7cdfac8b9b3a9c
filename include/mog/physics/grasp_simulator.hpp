#pragma once
// CheckGraspSuccess (paper, sec. 6.2): a physics simulation of one push-grasp. The rest
// of mog talks to this interface; only the MuJoCo implementation sees MuJoCo.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mog/geom/pose2.hpp"
#include "mog/grasp/grasp.hpp"
#include "mog/model/timing.hpp"
#include "mog/physics/failure.hpp"

namespace mog::physics {

/// The outcome of one simulated grasp.
enum class Verdict : std::uint8_t {
  success,
  failure,
  /// The simulation itself went wrong (a MuJoCo warning or error, NaN, an energy
  /// blow-up, deep penetration, jaws that never come to rest): no statement about the
  /// grasp. Planners treat it as not a success.
  inconclusive,
};

std::string_view to_string(Verdict v);

/// What "the grasp succeeded" means. See docs/physics.md for the measurements behind the
/// choice of the default.
enum class SuccessCriterion : std::uint8_t {
  /// Default. Close with the paper's near-frictionless contact between objects
  /// (mu = 0.01); the jaws must come to rest on a frictionless line equilibrium (closed
  /// gap >= h_fmin - line_tolerance, every group object between the jaws); then lift with
  /// realistic friction between objects (object_lift_friction) and every group object
  /// must rise with the gripper.
  lift,
  /// The paper's released code: after closing, gap >= h_fmin - half the smallest minimum
  /// diameter of the group, and every group object still overlaps the closed region.
  /// No lift.
  gap,
  /// The paper's text taken literally: lift with the closing phase's object friction
  /// (object_friction: frictionless by default, the paper used 0.01). Inner objects of a
  /// row are then held by 2 x object_friction x force at most, so the verdict mostly
  /// measures object mass. For comparison only.
  lift_frictionless,
  /// Friction-aware grasps (docs/design.md, "Frictional grasps"): close with friction
  /// between objects (object_friction, an estimate of the table's), with no line
  /// equilibrium required, then lift with object_lift_friction; every group object must
  /// stay between the jaws and rise with the gripper. Friction may hold a group that never
  /// lines up.
  lift_frictional,
};

std::string_view to_string(SuccessCriterion c);
/// "lift", "gap", "lift-frictionless", "lift-frictional".
std::optional<SuccessCriterion> parse_criterion(std::string_view text);
/// Every criterion's name, ", " between them.
std::string criterion_names();

/// Physics parameters. Units on every field; defaults are documented in docs/physics.md.
struct PhysicsOptions {
  SuccessCriterion criterion = SuccessCriterion::lift;
  /// Objects move in the plane (x, y, yaw) and may rise (z), but cannot tilt: the
  /// paper's planar world. The table is then the z joint's lower limit and its friction
  /// a dry friction on the planar joints (mu m g, and mu m g r_mean for turning), which
  /// spares 4+ table contacts per object. Off: free 6-DOF bodies on a table plane.
  bool planar_objects = true;
  /// Time step while the jaws close. 1 ms leaves 18-30 % of the protocol's admissible
  /// grasps with t1 prisms inconclusive (contacts 2+ mm deep after wedged objects are
  /// ejected) and changes verdicts; 0.5 ms and 0.25 ms agree (docs/physics.md).
  double timestep_s = 0.0005;
  /// Time step while lifting and holding: the clamped objects move as one, gently.
  double lift_timestep_s = 0.001;
  /// Free closing speed of each jaw; the Robotiq 2F-85 closes at 0.02-0.15 m/s.
  double close_speed_mps = 0.15;
  /// Object density. Heavier than the real 10-30 g objects so contacts under 100 N
  /// penetrate < 0.1 mm; light enough that 7 objects weigh 7 % of the jaws' friction.
  double object_density_kg_m3 = 10000.0;
  /// > 0: every object has this mass whatever its size (the released code: 2 kg) and
  /// object_density_kg_m3 is not used; 0: the mass follows from the density.
  double object_mass_kg = 0.0;
  /// Mass of each jaw plate (the released code: 1000 kg).
  double jaw_mass_kg = 1.0;
  double jaw_friction = 0.5;           ///< rubber pads
  double table_friction = 0.3;         ///< plastic on a table
  /// Between objects while closing. 0 (the default) is exactly frictionless, the paper's
  /// assumption, simulated as frictionless contacts; the paper's simulations used 0.01.
  double object_friction = 0.0;
  double object_lift_friction = 0.3;   ///< between objects while lifting (criterion lift)
  double lift_height_m = 0.01;
  /// Minimum-jerk lift: peak acceleration 16 m/s^2. Shorter lifts, even without lag, let
  /// objects that slip slowly stay within the slip tolerance and change verdicts (30 ms:
  /// 47 of 2337, docs/physics.md).
  double lift_duration_s = 0.06;
  /// Held still after the lift. 10 ms with the kinematic lift; the servo lift
  /// (kinematic_lift off) lags and needs 20 ms to reach the height.
  double hold_duration_s = 0.01;
  double max_close_duration_s = 1.0;   ///< jaws not at rest by then: inconclusive
  /// The jaws are at rest when each moved less than rest_speed x rest_window over the
  /// last rest_window.
  double rest_speed_mps = 0.005;
  double rest_window_s = 0.01;
  /// The jaws start this far before the first object in S: the free stroke before it
  /// changes nothing and costs steps.
  double preposition_clearance_m = 5e-4;
  double line_tolerance_m = 1e-3;      ///< criterion lift: closed gap >= h_fmin - this
  double slip_tolerance_m = 4e-3;      ///< an object is held when it rose >= gripper rise - this
  /// Objects farther than this from the region the gripper can reach are left out of the
  /// simulation (they cannot be touched in one grasp).
  double neighbourhood_m = 0.04;
  /// A contact deeper than this (m) means the solver failed to separate two bodies: the
  /// simulation is inconclusive.
  double max_penetration_m = 2e-3;
  /// Record the state every this many seconds when frames are requested.
  double frame_interval_s = 0.01;
  /// Criteria lift and gap: stop closing as soon as a group object that was between the
  /// jaws at the start no longer overlaps the region between them; the verdict is then
  /// the failure "escaped" (no object seen leave ever came back: docs/physics.md). Saves
  /// a fifth of the steps of a typical failure; final_gap_m and final_poses are then
  /// those of that moment. Off: close until the jaws rest.
  bool stop_on_escape = true;
  /// On: each jaw's motor pushes against a joint damping of force / close_speed, so a free
  /// jaw closes at close_speed_mps and a stalled one pushes with the gripper force, and the
  /// jaws start at close_speed. Off: an undamped motor of the gripper force accelerates
  /// each jaw from rest (the released code: 100 N on a 1000 kg plate).
  bool damped_jaws = true;
  /// > 0: close for exactly this long (the released code: 3 s), with no rest test and no
  /// early stop on an escaped object, then judge; 0: close until the jaws rest, within
  /// max_close_duration_s.
  double fixed_close_duration_s = 0.0;
  /// On: every object is a hollow frame, each footprint edge a box wall kHollowWall thick
  /// inside the footprint (the released code's model); off: a solid prism.
  bool hollow_objects = false;
  /// The gripper's height follows the lift profile exactly: the lift joint's position and
  /// velocity are set to the profile's before every step, and a force gives it the
  /// profile's acceleration within the step, so contacts carry the objects as a gripper
  /// that cannot lag would. Off: a position servo follows the profile (it lags: shorter
  /// lifts or holds than 60 + 20 ms leave the gripper short of the height).
  bool kinematic_lift = true;
  /// Criterion lift: stop closing once the gap has stayed below h_fmin - line_tolerance -
  /// line_stop_margin for line_stop_window_s; the verdict is then the failure "not in a
  /// line" with the gap of that moment. 0 turns the stop off (close until the jaws rest).
  double line_stop_window_s = 0.01;
  double line_stop_margin_m = 1e-3;
};

/// The planner's model of friction between objects: frictionless (the paper's, and the
/// default) or frictional (criterion lift_frictional with kFrictionEstimate).
enum class FrictionModel : std::uint8_t { frictionless, frictional };
std::string_view to_string(FrictionModel m);
std::optional<FrictionModel> parse_friction_model(std::string_view text);
/// Every friction model's name, ", " between them.
std::string friction_model_names();

/// The frictional model's friction between objects: the low end of plastic on plastic
/// (0.2-0.4), so that a grasp it accepts holds with less friction than a table of
/// plastic objects has; the plant's own value stays unknown to the planner.
inline constexpr double kFrictionEstimate = 0.2;

/// `physics` with the friction model: frictional sets criterion lift_frictional and both
/// object frictions to kFrictionEstimate; frictionless changes nothing.
PhysicsOptions with_friction_model(PhysicsOptions physics, FrictionModel model);

/// Wall thickness of a hollow object (PhysicsOptions::hollow_objects), m.
inline constexpr double kHollowWall = 1e-3;

/// The physics settings of the paper's released script (docs/physics.md, "The released
/// code's physics"): 2 kg objects, friction 0.01 between objects and 0.05 on the table,
/// 1000 kg plates of friction 0.4 each pushed by an undamped 100 N motor from the open
/// position, a 1 ms Euler step, 3 s of closing, the gap criterion, no lift.
[[nodiscard]] PhysicsOptions reference_physics_options();

/// The named presets: "mog" (PhysicsOptions{}) and "reference"
/// (reference_physics_options()); nullopt for any other name.
[[nodiscard]] std::optional<PhysicsOptions> physics_preset(std::string_view name);

/// The state at one instant, for pictures of a simulated grasp.
struct Frame {
  double time_s = 0.0;
  std::string phase;                   ///< "close", "lift"
  std::vector<geom::Pose2> poses;      ///< every scene object (unsimulated ones stay put)
  std::vector<double> heights_m;       ///< every scene object's rise of its base above the table
  double left_jaw_travel_m = 0.0;      ///< how far each jaw has moved in from the open position
  double right_jaw_travel_m = 0.0;
  double lift_m = 0.0;                 ///< gripper rise
  /// How far the gripper has moved horizontally from the grasp (world frame, m): the
  /// picking cell carries its load to the bin; zero in a grasp check.
  geom::Vec2 gripper_offset_m;
};

/// What one simulation found. Indices are scene indices.
struct SimulationResult {
  Verdict verdict = Verdict::inconclusive;
  SuccessCriterion criterion = SuccessCriterion::lift;
  /// Why it failed or was inconclusive (kind none on success), and its sentence,
  /// describe(failure): empty on success.
  Failure failure;
  std::string reason;
  /// Sets failure and reason.
  void set_failure(Failure f);
  std::vector<std::size_t> held;       ///< objects lifted with the gripper (lift criteria)
  double final_gap_m = 0.0;            ///< between the inner jaw faces once at rest (or at an escape)
  double h_fmin_m = 0.0;
  /// The released code's criterion, for comparison (at the moment closing stopped: judge
  /// it with line_stop_window_s = 0, which closes to rest).
  bool gap_criterion_met = false;
  std::vector<geom::Pose2> final_poses;  ///< every scene object
  std::vector<double> final_tilt_rad;      ///< every scene object: angle of its z axis from vertical
  std::size_t steps = 0;
  double sim_time_s = 0.0;             ///< simulated time
  model::Timing timing;                ///< wall time of the run
  std::vector<Frame> frames;           ///< when requested
};

/// Simulates grasps on one scene. Implementations are read-only after construction and
/// simulate() may be called from several threads at once; results do not depend on the
/// thread count. Not copyable.
class GraspSimulator {
 public:
  GraspSimulator() = default;
  GraspSimulator(const GraspSimulator&) = delete;
  GraspSimulator& operator=(const GraspSimulator&) = delete;
  virtual ~GraspSimulator() = default;

  /// Closes the jaws at `g`, then (by the criterion) lifts, and judges whether every
  /// object of `group` (scene indices, not empty) was grasped. Objects outside the group
  /// may be lifted too; `held` lists them. Never throws for a broken simulation or
  /// exhausted resources: that is an inconclusive verdict. Throws std::invalid_argument
  /// for an empty group or an index outside the scene.
  [[nodiscard]] virtual SimulationResult simulate(const grasp::Grasp& g, std::span<const std::size_t> group,
                                                  bool record_frames = false) const = 0;

  /// Lets the scene evolve for `duration_s` with the gripper far above it, open: objects
  /// at rest must stay at rest. The verdict is success unless the simulation broke.
  [[nodiscard]] virtual SimulationResult rest(double duration_s) const = 0;

  [[nodiscard]] virtual const PhysicsOptions& options() const = 0;
};

}  // namespace mog::physics
