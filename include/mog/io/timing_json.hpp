#pragma once
// Measured times in JSON: the names results write them under, and results compared
// without them. Every wall time mog measures, and every value computed from one (picks
// per hour add the measured planning time to the motion time), is written under one of
// timing_keys(); nothing deterministic is.

#include <span>
#include <string_view>

#include "mog/io/json_read.hpp"
#include "mog/model/timing.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::io {

/// The JSON names of measured times and of values computed from them.
[[nodiscard]] std::span<const std::string_view> timing_keys();

/// `j` with every member named in timing_keys() removed, at any depth (in arrays too):
/// what two runs of the same seed must agree on.
[[nodiscard]] Json without_timing(Json j);

/// j["wall_time_s"].
void write_timing(Json& j, const model::Timing& t);
/// j["planning_time_s"], j["candidates_time_s"], j["simulator_setup_time_s"].
void write_timing(Json& j, const plan::PlanTiming& t);

}  // namespace mog::io
