#pragma once
// The picker's steps, reports and state as JSON (docs/robot.md): what `mog next` prints
// and keeps in its state file, and what Python's mog.Picker saves.

#include <string>
#include <string_view>

#include "mog/io/json_read.hpp"
#include "mog/pick/picker.hpp"

namespace mog::io {

/// A step: attempt, group, grasp [x, y, theta] (table frame, as planned), planning_time_s,
/// groups_planned, simulations, objects_seen; with a robot also id ("attempt N") and the
/// robot-frame fields of io/robot_json.hpp (moveit_msgs/Grasp's names).
Json step_to_json(const pick::Step& step);
/// The inverse. Throws InputError (no source) naming the field.
pick::Step step_from_json(const Json& j, const std::string& path = {});

/// A report as `mog next --report` takes it: "picked:a,b" (these ids reached the bin),
/// "picked" (something did; the next observation tells what) or "failed". Throws
/// InputError naming `source`.
pick::StepReport parse_report(std::string_view text, const std::string& source);

/// Every field of the picking options (the robot's block when there is one), so that a
/// run resumed from a state plans exactly as it began. Throws std::invalid_argument for
/// options JSON cannot carry (a custom success model).
Json picking_options_state_to_json(const pick::PickingOptions& o);
/// The inverse; absent fields keep their defaults. Throws InputError (no source).
pick::PickingOptions picking_options_state_from_json(const Json& j, const std::string& path);

/// The state: {"format": "mog-picker-state", "version": 1, "options", "draws" (the
/// single mode's generator, four 64-bit words in hex), "started", "on_table",
/// "last_planned" [{"id", "pose"}], "failed" [[ids]], "objects_total", "attempts" (as
/// mog pick's attempts_log, with robot-frame fields), "stopped", "stop" {reason,
/// detail}, "final_planning_time_s", "pending" (an attempt without outcome, or null),
/// "pending_report" ("none", "success")}. Recorded tables and frames are not kept.
Json picker_state_to_json(const pick::PickerState& state);
/// The inverse; reading what picker_state_to_json wrote gives the same state. Throws
/// InputError (no source) naming the field.
pick::PickerState picker_state_from_json(const Json& j, const std::string& path = {});

}  // namespace mog::io
