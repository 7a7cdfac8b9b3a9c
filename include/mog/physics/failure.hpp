#pragma once
// Why a simulated grasp or an attempt in the picking cell did not succeed, as data. The
// text people read (SimulationResult::reason, Execution::reason) is rendered from it by
// describe(); programs decide on the kind, never on the words.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mog::physics {

enum class FailureKind : std::uint8_t {
  none,            ///< a success, or an attempt that put something into the bin
  // a grasp that failed (the simulator; jaws_land also an attempt in the cell)
  jaws_land,       ///< the open jaws come down on an object (`object`)
  out_of_reach,    ///< a group object (`object`) is not in the simulated neighbourhood
  escaped,         ///< a group object (`object`) left the region between the jaws while they closed
  not_in_line,     ///< criterion lift: the jaws closed below h_fmin, the objects are not in a line
  gap_too_small,   ///< criterion gap: the jaws closed below the gap the released code requires
  not_lifted,      ///< a group object (`object`) did not rise with the gripper
  // an attempt in the picking cell that picked nothing
  table_empty,     ///< there was nothing on the table
  nothing_lifted,  ///< the gripper closed and rose with nothing
  dropped,         ///< everything lifted fell before the bin
  robot_missed,    ///< a robot reported that nothing reached the bin
  nothing_gone,    ///< the table seen after a robot's step still held every object planned on
  push_lands,      ///< a push: the closed jaws would come down on an object (`object`)
  // the simulation said nothing about the grasp (an inconclusive verdict or outcome)
  model_error,     ///< MuJoCo could not build the model (`detail`: its message)
  left_out,        ///< an object in reach (`object`) was left out of the model
  broken,          ///< the simulation broke (`detail`: a warning, NaN, an energy blow-up, ...)
  mujoco_error,    ///< MuJoCo raised an error (`detail`: its message)
  out_of_memory,
  /// A cell that said why in words only (a robot's report): `detail` is its text.
  unspecified,
};

/// "none", "jaws_land", "out_of_reach", "escaped", "not_in_line", "gap_too_small",
/// "not_lifted", "table_empty", "nothing_lifted", "dropped", "robot_missed", "nothing_gone",
/// "push_lands", "model_error", "left_out", "broken", "mujoco_error", "out_of_memory", "unspecified".
std::string_view to_string(FailureKind k);
std::optional<FailureKind> parse_failure_kind(std::string_view text);
/// Every kind's name, ", " between them, for messages.
std::string failure_kind_names();

/// A failure's kind and the facts its text is made of.
struct Failure {
  FailureKind kind = FailureKind::none;
  std::string object;           ///< the object's id, for the kinds that name one
  std::string detail;           ///< the engine's or the cell's own words, for the kinds that carry them
  double gap_m = 0.0;           ///< not_in_line, gap_too_small: the gap the jaws closed to
  double required_gap_m = 0.0;  ///< not_in_line: h_fmin; gap_too_small: h_fmin - the released code's tolerance

  [[nodiscard]] static Failure of(FailureKind kind, std::string object = {});
  [[nodiscard]] static Failure with_detail(FailureKind kind, std::string detail);
  /// not_in_line or gap_too_small: the jaws closed to `gap_m`, `required_gap_m` needed.
  [[nodiscard]] static Failure short_gap(FailureKind kind, double gap_m, double required_gap_m);
};

/// The sentence for a failure ("object r_1 escaped the jaws"); empty for kind none.
[[nodiscard]] std::string describe(const Failure& f);

}  // namespace mog::physics
