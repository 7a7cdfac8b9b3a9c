#pragma once
// Wall-clock time measured while a result was computed. It changes from run to run and
// with the machine, so each result keeps it apart from its deterministic part, in a
// `timing` member of one of these types; the JSON writers put it under the names that
// io/timing_json.hpp lists, and comparisons of results leave exactly those out
// (io::without_timing).

namespace mog::model {

/// The wall time of one computation (a simulated grasp, an executed attempt), s.
struct Timing {
  double wall_s = 0.0;
};

}  // namespace mog::model
