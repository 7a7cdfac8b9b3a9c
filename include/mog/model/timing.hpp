#pragma once
// Wall-clock time measured while a result was computed. It changes from run to run and
// with the machine, so each result keeps it apart from its deterministic part, in a
// `timing` member of one of these types; the JSON writers put it under the names that
// io/timing_json.hpp lists, and comparisons of results leave exactly those out
// (io::without_timing).

#include <chrono>

namespace mog::model {

/// Seconds of wall time since `start` (steady clock).
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The wall time of one computation (a simulated grasp, an executed attempt), s.
struct Timing {
  double wall_s = 0.0;
};

}  // namespace mog::model
