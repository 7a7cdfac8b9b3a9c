#pragma once
// The picking cell that stands in for the robot (paper, sec. 3 and 7.4): a table with its
// objects, a parallel-jaw gripper on an arm, and a bin beside the table. It executes
// grasps physically and its table is the true state; planners only ever see
// observations of it. Only the MuJoCo implementation sees MuJoCo.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mog/geom/vec2.hpp"
#include "mog/grasp/grasp.hpp"
#include "mog/model/timing.hpp"
#include "mog/model/scene.hpp"
#include "mog/physics/grasp_simulator.hpp"

namespace mog::physics {

/// An axis-aligned rectangle of the table plane (world frame, m).
struct Rect {
  geom::Vec2 center;
  double size_x_m = 0.0;
  double size_y_m = 0.0;
  [[nodiscard]] bool contains(geom::Vec2 p) const;
};

/// Where things are in the cell (world frame = table frame, m). Defaults: a 0.7 x 0.5 m
/// table centred on the origin (within a UR5's reach from one side), a 0.2 x 0.3 m bin
/// beside its +x edge, 5 cm from it.
struct CellLayout {
  Rect table{{0.0, 0.0}, 0.7, 0.5};
  Rect bin{{0.45, 0.0}, 0.2, 0.3};
};

/// The physics of the plant and how the arm moves. See docs/picking.md for the
/// measurements behind each default.
struct CellOptions {
  /// The plant's physics: unlike the planner's model, objects rub on each other with real
  /// friction while the jaws close (default_plant_physics()).
  PhysicsOptions physics;
  CellLayout layout;
  double lift_height_m = 0.10;          ///< the gripper rises this far above the table before carrying
  double arm_speed_mps = 0.5;           ///< peak speed of the gripper when lifting and carrying
  double arm_acceleration_mps2 = 2.0;   ///< peak acceleration of those moves
  double hold_s = 0.1;                  ///< the loaded gripper holds still after lifting and after carrying
  double settle_s = 0.3;                ///< objects dropped on the way are left this long to come to rest
  /// Peak speed of a push (Push): slow enough that pushed objects slide with the gripper
  /// rather than fly ahead of it (docs/picking.md, "Pushes").
  double push_speed_mps = 0.1;
  /// Objects farther than this from every other, after an attempt, from the gripper's
  /// reach are not simulated (they cannot be touched). The plant's margin is wider than
  /// the planner's, because a squeezed row pushes its neighbours.
  double neighbourhood_m = 0.08;
};

/// The plant's default physics: the planner's defaults with what a table of plastic
/// objects does (docs/picking.md): friction 0.3 between objects while closing and
/// lifting, rubber jaw pads (0.8).
PhysicsOptions default_plant_physics();

/// CellOptions with default_plant_physics().
CellOptions default_cell_options();

/// How an attempt ended.
enum class AttemptOutcome : std::uint8_t {
  picked,        ///< at least one object reached the bin
  missed,        ///< the gripper closed and lifted, but nothing reached the bin
  jaws_landed,   ///< the open jaws came down on an object: nothing moved
  inconclusive,  ///< the plant's simulation broke (its reason says how): nothing moved
  pushed,        ///< a push was made (PickingCell::push): nothing picked, as meant
};

/// "picked", "missed", "jaws_landed", "inconclusive", "pushed".
std::string_view to_string(AttemptOutcome o);
std::optional<AttemptOutcome> parse_attempt_outcome(std::string_view text);
/// Every outcome's name, ", " between them.
std::string attempt_outcome_names();

/// What one executed grasp did. Ids are the table's object ids.
struct Execution {
  AttemptOutcome outcome = AttemptOutcome::missed;
  /// Why nothing was picked (kind none otherwise), and its sentence, describe(failure).
  Failure failure;
  std::string reason;
  /// Sets failure and reason.
  void set_failure(Failure f);
  std::vector<std::string> picked;      ///< into the bin (carried there, or dropped into it)
  std::vector<std::string> dropped;     ///< lifted but fell back onto the table on the way
  std::vector<std::string> fell_off;    ///< left the table: on the floor, not picked
  std::vector<std::string> moved;       ///< still on the table, moved by more than 1 mm or 1 degree
  /// Objects whose resting pose was adjusted after the attempt because the simulation
  /// left them overlapping another (a dropped object on top of one, or solver
  /// penetration); the largest adjustment (m).
  std::vector<std::string> adjusted;
  double max_adjustment_m = 0.0;
  std::size_t simulated_objects = 0;    ///< objects in the plant's model for this attempt
  std::size_t steps = 0;
  double sim_time_s = 0.0;              ///< simulated time of the attempt
  model::Timing timing;                ///< wall time of the run
  /// When requested: the attempt seen from above. Object indices are those of the
  /// table before the attempt; gripper_offset_m follows the carry to the bin.
  std::vector<Frame> frames;
};

/// A straight push with the closed gripper (world frame): the closed jaws come down at
/// `start` with the closing axis along the push, move `length_m` along `direction_rad`
/// at grasping height, back off 2 mm and rise. The pushing face is the plates'
/// outer face: plate_length wide.
struct Push {
  geom::Vec2 start;
  double direction_rad = 0.0;  ///< from the table's x axis
  double length_m = 0.0;       ///< (0, 1] m
  friend bool operator==(const Push&, const Push&) = default;
};

/// How far the pushing face (the leading plate's outer face) lies ahead of Push::start,
/// along the push (m): half the closed jaws' gap and a plate's thickness.
double push_face_offset_m(const model::Gripper& gripper);
/// How far each jaw has moved in from the open position while a push's jaws are closed (m).
double push_jaw_travel_m(const model::Gripper& gripper);
/// The gripper's pose where a push comes down: at its start, the closing axis along it.
grasp::Grasp push_start_pose(const Push& push);

/// How the arm moves an attempt's load (table frame, m), as a robot-frame step says.
struct ArmMotion {
  double lift_height_m = 0.10;   ///< straight up after closing
  geom::Vec2 drop_m{0.45, 0.0};  ///< where the load is carried, over the bin
};

/// The cell. Not copyable; one thread at a time.
class PickingCell {
 public:
  PickingCell() = default;
  PickingCell(const PickingCell&) = delete;
  PickingCell& operator=(const PickingCell&) = delete;
  virtual ~PickingCell() = default;

  /// The true state: the objects still on the table, where they lie.
  [[nodiscard]] virtual const model::Scene& table() const = 0;
  /// Executes `g` (world frame): the open gripper descends at g (if its jaws would land
  /// on an object, the attempt ends there and nothing moves); the jaws close with the
  /// gripper force; the gripper lifts lift_height and carries its load to the bin;
  /// objects in the gripper there are picked and leave the table; objects dropped on the
  /// way lie where they fell (on the table, in the bin, or off the table: lost). Never
  /// throws for a broken simulation: that is the inconclusive outcome and the table
  /// stays as it was.
  virtual Execution execute(const grasp::Grasp& g, bool record_frames = false) = 0;
  /// execute() with the lift and carry of `motion` in place of the options' lift height
  /// and the bin's centre. This default, for cells that do not model the arm's path,
  /// ignores `motion`.
  virtual Execution execute_with(const grasp::Grasp& g, const ArmMotion& motion, bool record_frames) {
    static_cast<void>(motion);
    return execute(g, record_frames);
  }
  /// Executes a push: nothing is picked. The outcome is jaws_landed (failure push_lands,
  /// nothing moved) when the closed jaws would come down on an object, inconclusive when
  /// the simulation broke (nothing moved), otherwise pushed;
  /// `moved` and `fell_off` say what the push did. Throws std::invalid_argument for a
  /// push that is not finite or not in (0, 1] m long, std::logic_error from a cell that
  /// cannot push.
  virtual Execution push(const Push& p, bool record_frames = false) {
    static_cast<void>(p);
    static_cast<void>(record_frames);
    throw std::logic_error("this cell cannot push");
  }
  [[nodiscard]] virtual const CellOptions& options() const = 0;
};

/// A MuJoCo cell holding `table`. Each attempt simulates the objects near the grasp with
/// options.physics; the others stay put. Throws InputError (path "objects[i]") when an
/// object does not lie on the table, and std::invalid_argument for options out of range.
std::unique_ptr<PickingCell> make_mujoco_cell(const model::Scene& table, const CellOptions& options = default_cell_options());

}  // namespace mog::physics
