#pragma once
// Pictures of a picking run: the cell's table before an attempt with the planned grasp
// and what it picked.

#include <string>

#include "mog/physics/picking_cell.hpp"
#include "mog/pick/picking.hpp"
#include "mog/viz/scene_render.hpp"

namespace mog::viz {

/// A push drawn as the closed jaws where they come down and, faded, where the push ends.
std::vector<GraspMark> push_marks(const physics::Push& push, const model::Gripper& gripper);

/// The table and bin of `layout`, the objects of `table` (the true state before the
/// attempt), the planned grasp in full (a push: push_marks); the planned group outlined in blue, the objects
/// the attempt picked in green, those it dropped or lost in red. The caption gives the
/// attempt, its outcome and the objects left.
std::string render_attempt_svg(const model::Scene& table, const pick::AttemptRecord& attempt,
                               const physics::CellLayout& layout, double width_px = 900.0);

/// The table at the end of a run, with the run's metrics in the caption.
std::string render_final_table_svg(const model::Scene& table, const pick::PickingResult& result,
                                   const physics::CellLayout& layout, double width_px = 900.0);

}  // namespace mog::viz
