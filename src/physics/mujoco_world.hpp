#pragma once
// One compiled MuJoCo world of a scene's objects near a focus and the gripper, and the
// phases of a grasp played in it (close, lift, carry, settle). Both the grasp check
// (GraspSimulator) and the picking cell's plant are built on it. Private to physics.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <new>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "mog/grasp/conditions.hpp"
#include "mog/model/scene.hpp"
#include "mog/physics/failure.hpp"
#include "mog/physics/grasp_simulator.hpp"
#include "model_cache.hpp"
#include "mujoco_runtime.hpp"

namespace mog::physics::detail {

/// The simulation cannot be trusted; the message says why. Phases throw it; the caller
/// turns it into an inconclusive verdict.
class Inconclusive : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `body` (the phases of one run) and returns what broke it: kind none when it
/// finished, else broken (an Inconclusive), mujoco_error or out_of_memory.
template <class Body>
[[nodiscard]] Failure guarded(Body&& body) {
  try {
    body();
  } catch (const Inconclusive& e) {
    return Failure::with_detail(FailureKind::broken, e.what());
  } catch (const MujocoError& e) {
    return Failure::with_detail(FailureKind::mujoco_error, e.what());
  } catch (const std::bad_alloc&) {
    return Failure::of(FailureKind::out_of_memory);
  }
  return {};
}

/// A phase of a run: its name in frames ("close") and in messages ("closing").
struct Phase {
  const char* name;
  const char* doing;
};
inline constexpr Phase kClosePhase{"close", "closing"};
inline constexpr Phase kLiftPhase{"lift", "lifting"};
inline constexpr Phase kCarryPhase{"carry", "carrying"};
inline constexpr Phase kSettlePhase{"settle", "settling"};
inline constexpr Phase kRestPhase{"rest", "resting"};

/// The state of one run of a world: its mjData and what the phases share.
struct Run {
  DataPtr data;
  grasp::Grasp grasp;
  double lift0 = 0.0;                 ///< the lift joint's position at the start (m)
  geom::Vec2 carried_m;               ///< the carry servos' target offset, world frame (m)
  bool record = false;
  double next_frame_time_s = 0.0;
  SimulationResult* result = nullptr; ///< steps and frames are counted here
  std::vector<mjtNum> scratch;        ///< state saved around a side-effect-free kinematics
};

/// How closing ended.
enum class CloseEnd : std::uint8_t {
  rest,     ///< both jaws at rest
  escaped,  ///< a watched object left the region between the jaws
  narrow,   ///< the gap stayed below the narrow gap for the narrow window
};

/// Closing tests for escaped objects every this many steps (5 ms at the 0.5 ms step).
inline constexpr std::size_t kEscapeTestSteps = 10;

/// Read-only after construction; runs may go on in several threads at once, each with
/// its own Run. Not copyable.
class MujocoWorld {
 public:
  /// `focus_W` as for make_mujoco_simulator. `carry_joints` adds two horizontal slides
  /// with position servos between the mocap base and the gripper, so the gripper can
  /// carry its load sideways (the picking cell); the grasp check's model has none.
  MujocoWorld(const model::Scene& scene, const PhysicsOptions& options, std::span<const geom::Vec2> focus_W,
              bool carry_joints = false);
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  [[nodiscard]] const model::Scene& scene() const { return scene_; }
  [[nodiscard]] const PhysicsOptions& options() const { return options_; }
  /// False when MuJoCo refused the model; load_error() says why.
  [[nodiscard]] bool loaded() const { return close_model_ != nullptr; }
  [[nodiscard]] const std::string& load_error() const { return load_error_; }
  /// The scene's objects, all of them, for collision checks of the open jaws.
  [[nodiscard]] const grasp::GraspEvaluator& all_objects() const { return all_objects_; }
  /// Model order of a scene object, or -1 when it is left out of the model.
  [[nodiscard]] int model_index(std::size_t scene_index) const { return model_index_[scene_index]; }
  /// Scene indices of the simulated objects, in model order.
  [[nodiscard]] std::span<const std::size_t> simulated() const { return simulated_; }

  /// The model of the closing phase; of the lift with object_lift_friction (criterion
  /// lift and the plant), and of the lift with the closing phase's friction.
  [[nodiscard]] const mjModel* close_model() const { return close_model_.get(); }
  [[nodiscard]] const mjModel* lift_model() const { return lift_model_.get(); }
  [[nodiscard]] const mjModel* frictionless_lift_model() const { return frictionless_lift_model_.get(); }

  /// A fresh run with the open gripper at `g` and each jaw just before the first object
  /// in S (`open` are the conditions of all objects at g). Throws Inconclusive when no
  /// data can be allocated.
  void start(Run& run, const grasp::Grasp& g, const grasp::ConditionResult& open, bool record,
             SimulationResult& result) const;
  /// A fresh run with the open gripper far above the table, its motors off.
  void start_away(Run& run, SimulationResult& result) const;
  /// Closes until both jaws rest, or until an object of `watched` (scene indices) no
  /// longer overlaps the region between the jaws (tested every kEscapeTestSteps steps, on
  /// the state as it is, without disturbing it): nothing seen in the reference checks
  /// comes back once out, so the grasp has failed then. With `narrow_window_s` > 0, also
  /// stops once the gap has stayed below `narrow_gap_m` for that long (tested every
  /// step). Throws Inconclusive.
  CloseEnd close(Run& run, std::span<const std::size_t> watched = {}, double narrow_gap_m = 0.0,
                 double narrow_window_s = 0.0) const;
  /// The gap between the inner jaw faces now (m).
  [[nodiscard]] double gap(const Run& run) const;
  /// The first object of `group` that no longer overlaps the closed region between the
  /// jaws, or empty.
  [[nodiscard]] std::string escaped(const Run& run, std::span<const std::size_t> group) const;
  /// The objects of `group` that overlap the region between the jaws now.
  [[nodiscard]] std::vector<std::size_t> between_jaws(const Run& run, std::span<const std::size_t> group) const;
  /// Raises the gripper by `height_m` along a minimum-jerk profile of `duration_s`, holds
  /// it for `hold_s`, all in model `m`: by the lift servo, or `kinematic`ally (the lift
  /// joint's position and velocity set to the profile's before each step, with the force
  /// that gives it the profile's acceleration). Returns the gripper's rise (m). Throws
  /// Inconclusive, also when the gripper rose less than 80 % of the height.
  double lift(Run& run, const mjModel* m, double height_m, double duration_s, double hold_s,
              bool kinematic = false) const;
  /// Scene indices of the simulated objects that rose at least `rise_m` - slip_tolerance
  /// since the start.
  [[nodiscard]] std::vector<std::size_t> risen(const Run& run, double rise_m, std::span<const double> z0) const;
  /// Heights of the simulated objects' centres of mass now (m), model order.
  [[nodiscard]] std::vector<double> heights(const Run& run) const;
  /// Carries the gripper by `offset_W` (world frame) along a minimum-jerk profile of
  /// `duration_s`, then holds for `hold_s`. Needs carry joints. Throws Inconclusive.
  void carry(Run& run, const mjModel* m, geom::Vec2 offset_W, double duration_s, double hold_s) const;
  /// Steps model `m` for `duration_s` with the controls as they are. Throws Inconclusive.
  void wait(Run& run, const mjModel* m, double duration_s, const Phase& phase) const;
  /// Poses of every scene object (unsimulated ones where the scene has them) and their
  /// tilts, into the run's result; sim_time_s too.
  void store_final_state(Run& run) const;
  /// The world pose of simulated object k (model order) now.
  [[nodiscard]] geom::Pose2 pose_of(const mjData* d, std::size_t k) const;
  /// The world position of the gripper's centre between the jaws now.
  [[nodiscard]] geom::Vec2 gripper_position(const Run& run) const;
  /// Returns the run's data to the pool.
  void finish(Run& run) const;

 private:
  void select_objects(std::span<const geom::Vec2> focus_W);
  // the compiled structure of the model and the close model placed at the scene's poses.
  void load(bool carry_joints);
  void find_parts(bool carry_joints);
  // whether scene object i overlaps the region between the jaws in state d.
  [[nodiscard]] bool is_between_jaws(const mjData* d, const grasp::Grasp& g, std::size_t i) const;
  [[nodiscard]] DataPtr acquire() const;
  void release(DataPtr d) const;
  [[nodiscard]] std::string health(const mjModel* m, const mjData* d, double previous_time) const;
  [[nodiscard]] std::string body_label(const mjModel* m, int geom) const;
  // one step of `m` with the health check and frame recording.
  void step(Run& run, const mjModel* m, const Phase& phase) const;
  void record(Run& run, const char* phase) const;

  model::Scene scene_;
  PhysicsOptions options_;
  grasp::GraspEvaluator all_objects_;
  std::vector<std::size_t> simulated_;  // scene indices, in model order
  std::vector<int> model_index_;        // scene index -> model order, or -1
  ModelPtr close_model_;
  ModelPtr lift_model_;                 // object_lift_friction and the lift step
  ModelPtr frictionless_lift_model_;    // the lift step, closing friction
  std::string load_error_;
  int q_left_ = 0, q_right_ = 0, q_lift_ = 0, v_left_ = 0, v_right_ = 0, v_lift_ = 0;
  int a_left_ = 0, a_right_ = 0, a_lift_ = 0, mocap_ = 0;
  int q_carry_x_ = -1, q_carry_y_ = -1, a_carry_x_ = -1, a_carry_y_ = -1;
  std::vector<int> body_;  // object bodies, model order
  std::shared_ptr<const CompiledStructure> structure_;  // the compiled model and its data pool
};

/// PhysicsOptions whose values would make step counts or buffers meaningless are
/// programming errors: throws std::invalid_argument.
const PhysicsOptions& checked(const PhysicsOptions& o);

/// Position of a minimum-jerk profile from 0 to 1 at phase tau in [0, 1].
double minimum_jerk(double tau);

/// The shortest duration (s) of a minimum-jerk move over `distance_m` whose peak speed
/// and peak acceleration stay within the limits.
double minimum_jerk_duration(double distance_m, double max_speed_mps, double max_acceleration_mps2);

}  // namespace mog::physics::detail
