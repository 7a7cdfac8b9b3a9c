#pragma once
// The simulated picking cell behind its camera, as a Cell: what run_picking drives, and
// what stands in for a robot in mog.pick(cell=...) and examples/python/robot_loop.py.

#include <memory>
#include <optional>
#include <vector>

#include "mog/model/rng.hpp"
#include "mog/physics/picking_cell.hpp"
#include "mog/pick/cell.hpp"
#include "mog/pick/cell_observer.hpp"

namespace mog::pick {

/// Throws InputError naming `source` and "bin_drop" unless the robot's drop point lies
/// over the cell's bin (x, y of the table frame).
void validate_drop_over_bin(const Robot& robot, const physics::CellLayout& layout, const std::string& source);

/// The camera of a run's options over a physics::PickingCell. With options.robot the cell
/// executes what a robot is sent: the grasp is the step's grasp_pose mapped back to the
/// table frame (from_robot_frame), the gripper rises by the retreat's distance, and the
/// load goes to the drop pose; without a robot it executes the step's table-frame grasp.
class SimulatedCell final : public Cell {
 public:
  /// The camera's noise is drawn from options.seed, as run_picking's; with the RGB-D
  /// camera (options.camera.kind) each observation is a rendered frame, perceived. Throws
  /// InputError (source "robot") for an invalid robot or a drop point outside the plant's
  /// bin (path "bin_drop"), physics::RenderError when the RGB-D camera has no OpenGL.
  /// `plant` must outlive the cell.
  SimulatedCell(physics::PickingCell& plant, const PickingOptions& options);

  /// What the options' camera reports of the plant's true table.
  model::ResolvedObservation observe() override;
  /// Executes `step` in the plant (see the class); the report carries what perception made
  /// of the frame the step was planned on. Throws InputError (source "step") when the cell
  /// has a robot and the step has no robot-frame poses.
  std::optional<StepReport> execute(const Step& step) override;

  [[nodiscard]] physics::PickingCell& plant() { return plant_; }
  [[nodiscard]] const std::optional<Robot>& robot() const { return robot_; }

 private:
  physics::PickingCell& plant_;
  std::unique_ptr<CellObserver> camera_;
  std::optional<model::Scene> last_seen_;
  std::optional<PerceptionReport> last_perception_;
  std::vector<std::uint8_t> last_overlay_png_;
  std::optional<Robot> robot_;
  bool record_ = false;
};

}  // namespace mog::pick
