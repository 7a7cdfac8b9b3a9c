#include "mog/pick/simulated_cell.hpp"

#include "mog/model/input_error.hpp"
#include "mog/model/scene.hpp"

namespace mog::pick {

void validate_drop_over_bin(const Robot& robot, const physics::CellLayout& layout, const std::string& source) {
  const physics::Rect& bin = layout.bin;
  if (!bin.contains({robot.bin_drop_T.x, robot.bin_drop_T.y})) {
    throw InputError(source, "bin_drop",
                     "the drop point (" + format_number(robot.bin_drop_T.x) + ", " + format_number(robot.bin_drop_T.y) +
                         ") m lies outside the cell's bin (" + format_number(bin.size_x_m) + " x " +
                         format_number(bin.size_y_m) + " m centred on (" + format_number(bin.center.x) + ", " +
                         format_number(bin.center.y) + "))");
  }
}

SimulatedCell::SimulatedCell(physics::PickingCell& plant, const PickingOptions& options)
    : plant_(plant),
      camera_(std::make_unique<CellObserver>(options.camera, plant.table(), options.seed)),
      robot_(options.robot),
      record_(options.record) {
  if (!robot_) return;
  validate_robot(*robot_, "robot");
  validate_drop_over_bin(*robot_, plant_.options().layout, "robot");
}

model::ResolvedObservation SimulatedCell::observe() {
  CellObservation seen = camera_->observe(plant_.table(), last_seen_ ? &*last_seen_ : nullptr, record_);
  last_seen_ = seen.observation.scene;
  last_perception_ = std::move(seen.perception);
  last_overlay_png_ = std::move(seen.overlay_png);
  return std::move(seen.observation);
}

namespace {

// the ids picked that the observation the step was planned on did not hold.
std::vector<std::string> unseen_ids(const physics::Execution& e, const std::optional<model::Scene>& seen) {
  std::vector<std::string> out;
  for (const std::string& id : e.picked) {
    if (seen && !seen->find(id)) out.push_back(id);
  }
  return out;
}

}  // namespace

std::optional<StepReport> SimulatedCell::execute(const Step& step) {
  StepReport r;
  if (record_) r.table = plant_.table();
  r.perception = last_perception_;
  r.overlay_png = last_overlay_png_;
  if (step.push) {
    if (robot_ && !step.robot_push) {
      throw InputError("step", "push_start_pose", "the cell has a robot: the push must give its robot-frame poses");
    }
    // what the robot is sent: the start and end poses of the straight move.
    const physics::Push p =
        robot_ ? push_from_robot_frame(step.robot_push->push_start_pose, step.robot_push->push_end_pose, *robot_) : *step.push;
    r.execution = plant_.push(p, record_);
    return r;
  }
  if (!robot_) {
    r.execution = plant_.execute(step.grasp, record_);
    r.unseen = unseen_ids(r.execution, last_seen_);
    return r;
  }
  if (!step.robot) throw InputError("step", "grasp_pose", "the cell has a robot: the step must give its robot-frame poses");
  // what the robot is sent: the flange's grasp pose, the retreat, the drop pose.
  const RobotGrasp& rg = *step.robot;
  const grasp::Grasp g = from_robot_frame(rg.grasp_pose, *robot_);
  const model::Transform3 X_TB = model::inverse_rigid(robot_->base_from_table);
  const model::Vec3 drop_T = model::transform_point(X_TB, tcp_position(rg.drop_pose, *robot_));
  physics::ArmMotion motion;
  motion.lift_height_m = rg.post_grasp_retreat.desired_distance_m;
  motion.drop_m = {drop_T.x, drop_T.y};
  r.execution = plant_.execute_with(g, motion, record_);
  r.unseen = unseen_ids(r.execution, last_seen_);
  return r;
}

}  // namespace mog::pick
