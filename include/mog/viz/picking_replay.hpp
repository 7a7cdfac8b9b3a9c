#pragma once
// A picking run as a replay page: one episode per attempt, over the cell's table as it was
// before that attempt, the objects coloured by what the attempt did to them, the metrics of
// the run so far beside it (docs/replay.md).

#include <string>
#include <utility>
#include <vector>

#include "mog/physics/picking_cell.hpp"
#include "mog/pick/picking.hpp"
#include "mog/viz/replay_page.hpp"

namespace mog::viz {

/// The fates of an object in a picking attempt: picked (into the bin, carried or dropped
/// there), dropped (lifted, fell back onto the table), fell_off (left the table: lost),
/// moved (pushed on the table by more than 1 mm or 1 degree), untouched, landed_on (an open
/// jaw came down on it: the attempt stopped before closing).
std::vector<ReplayFate> picking_fates();

/// The fate of every object of `table` (the true table before attempt `a`), in table order.
std::vector<std::string> attempt_fates(const model::Scene& table, const pick::AttemptRecord& a);

struct PickingReplayOptions {
  std::string title;
  /// Frames of the carry to the bin and of the settling are kept at most this often (s),
  /// those of the closing and lifting all (every 10 ms as the cell records them): the
  /// carry is half of an attempt's frames, and at 40 ms a carried object moves at most
  /// 2 cm between two frames. 0 keeps every frame.
  double carry_frame_interval_s = 0.04;
  /// The page's playback speed when it opens (one of kReplaySpeeds): an attempt lasts
  /// about 2 s of simulated time.
  double speed = 0.5;
  /// The arm's moves of attempts without a robot-frame grasp (those with one use its
  /// pre_grasp_approach and post_grasp_retreat): the descent from the pre-grasp height
  /// (m), pick::Robot's default, and the lift after closing (m), the cell's.
  double approach_distance_m = pick::Robot{}.approach_distance_m;
  double lift_height_m = physics::CellOptions{}.lift_height_m;
  /// The descent's minimum-jerk profile: the cell's arm speed (m/s) and acceleration
  /// (m/s^2) limits.
  double arm_speed_mps = physics::CellOptions{}.arm_speed_mps;
  double arm_acceleration_mps2 = physics::CellOptions{}.arm_acceleration_mps2;
};

/// The frames of the open gripper's descent onto a grasp (phase "approach"): from
/// `from_m` above the grasp down to `to_m` (0, or where its jaws land on an object), on a
/// minimum-jerk profile within the options' speed and acceleration, at most
/// carry_frame_interval_s apart (10 ms when that is 0), the objects of `table` at rest.
/// Their times start at 0; returns them and the descent's duration (s).
std::pair<std::vector<ReplayFrame>, double> approach_frames(const model::Scene& table, double from_m, double to_m,
                                                            const PickingReplayOptions& options);

/// The frames kept of a recorded attempt (see PickingReplayOptions::carry_frame_interval_s):
/// every frame of the closing and lifting, those of the carry and settling at least
/// `carry_interval_s` apart, the first of each phase and the last frame.
std::vector<ReplayFrame> thin_carry_frames(std::vector<ReplayFrame> frames, double carry_interval_s);

/// One episode per attempt of a run made with PickingOptions::record: the true table
/// before the attempt (AttemptRecord::table), the open gripper's descent from the
/// pre-grasp height (approach_frames) and then the cell's frames of it (an attempt whose
/// jaws landed has none: its descent ends where the jaws meet the object), fates by
/// attempt_fates, the planned group, the observation the planner saw when it differs from
/// the truth, the outcome and reason, and the run's metrics after the attempt. Throws
/// std::invalid_argument for a run without attempts or not recorded.
Replay picking_replay(const pick::PickingResult& run, const physics::CellLayout& layout,
                      const PickingReplayOptions& options = {});

}  // namespace mog::viz
