#include "mog/io/timing_json.hpp"

#include <algorithm>
#include <array>

namespace mog::io {

namespace {

constexpr std::array<std::string_view, 22> kTimingKeys{
    // measured
    "wall_time_s", "planning_time_s", "candidates_time_s", "simulator_setup_time_s", "simulation_times_s",
    "simulation_wall_time_s", "final_planning_time_s", "render_time_s", "perception_time_s", "time_s",
    // computed from what was measured
    "planning_time_mean_s", "planning_time_max_s", "planning_time_total_s", "planning_time_per_attempt_s",
    "attempt_planning_time_s", "attempt_time_s", "pph", "pph_ratio", "pph_over_single", "push_time_s", "push_time_per_table_s", "speedup_gp_over_rand_phys"};

bool is_timing_key(std::string_view key) {
  return std::find(kTimingKeys.begin(), kTimingKeys.end(), key) != kTimingKeys.end();
}

void strip(Json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      if (is_timing_key(it.key())) {
        it = j.erase(it);
      } else {
        strip(*it);
        ++it;
      }
    }
  } else if (j.is_array()) {
    for (Json& v : j) strip(v);
  }
}

}  // namespace

std::span<const std::string_view> timing_keys() { return kTimingKeys; }

Json without_timing(Json j) {
  strip(j);
  return j;
}

void write_timing(Json& j, const model::Timing& t) { j["wall_time_s"] = t.wall_s; }

void write_timing(Json& j, const plan::PlanTiming& t) {
  j["planning_time_s"] = t.planning_s;
  j["candidates_time_s"] = t.candidates_s;
  j["simulator_setup_time_s"] = t.simulator_setup_s;
}

}  // namespace mog::io
