#include "mog/physics/failure.hpp"

#include "mog/physics/grasp_simulator.hpp"
#include "mog/physics/picking_cell.hpp"

#include <array>
#include <utility>

#include "strprintf.hpp"

namespace mog::physics {

namespace {

constexpr std::array kKinds{FailureKind::none,          FailureKind::jaws_land,      FailureKind::out_of_reach,
                            FailureKind::escaped,       FailureKind::not_in_line,    FailureKind::gap_too_small,
                            FailureKind::not_lifted,    FailureKind::table_empty,    FailureKind::nothing_lifted,
                            FailureKind::dropped,       FailureKind::robot_missed,   FailureKind::nothing_gone,
                            FailureKind::push_lands,
                            FailureKind::model_error,    FailureKind::left_out,
                            FailureKind::broken,        FailureKind::mujoco_error,   FailureKind::out_of_memory,
                            FailureKind::unspecified};

}  // namespace

std::string_view to_string(FailureKind k) {
  switch (k) {
    case FailureKind::none: return "none";
    case FailureKind::jaws_land: return "jaws_land";
    case FailureKind::out_of_reach: return "out_of_reach";
    case FailureKind::escaped: return "escaped";
    case FailureKind::not_in_line: return "not_in_line";
    case FailureKind::gap_too_small: return "gap_too_small";
    case FailureKind::not_lifted: return "not_lifted";
    case FailureKind::table_empty: return "table_empty";
    case FailureKind::nothing_lifted: return "nothing_lifted";
    case FailureKind::dropped: return "dropped";
    case FailureKind::robot_missed: return "robot_missed";
    case FailureKind::nothing_gone: return "nothing_gone";
    case FailureKind::push_lands: return "push_lands";
    case FailureKind::model_error: return "model_error";
    case FailureKind::left_out: return "left_out";
    case FailureKind::broken: return "broken";
    case FailureKind::mujoco_error: return "mujoco_error";
    case FailureKind::out_of_memory: return "out_of_memory";
    case FailureKind::unspecified: return "unspecified";
  }
  return "unknown";
}

std::optional<FailureKind> parse_failure_kind(std::string_view text) {
  for (const FailureKind k : kKinds) {
    if (to_string(k) == text) return k;
  }
  return std::nullopt;
}

std::string failure_kind_names() {
  std::string names;
  for (const FailureKind k : kKinds) names.append(names.empty() ? "" : ", ").append(to_string(k));
  return names;
}

Failure Failure::of(FailureKind kind, std::string object) {
  Failure f;
  f.kind = kind;
  f.object = std::move(object);
  return f;
}

Failure Failure::with_detail(FailureKind kind, std::string detail) {
  Failure f;
  f.kind = kind;
  f.detail = std::move(detail);
  return f;
}

std::string describe(const Failure& f) {
  using detail::strprintf;
  switch (f.kind) {
    case FailureKind::none: return {};
    case FailureKind::jaws_land: return "the open jaws land on object " + f.object;
    case FailureKind::out_of_reach: return "object " + f.object + " is out of reach";
    case FailureKind::escaped: return "object " + f.object + " escaped the jaws";
    case FailureKind::not_in_line:
      return strprintf("the jaws closed to %.2f mm < h_fmin = %.2f mm: the objects are not in a line", 1e3 * f.gap_m,
                       1e3 * f.required_gap_m);
    case FailureKind::gap_too_small:
      return strprintf("the jaws closed to %.2f mm, below h_fmin - tolerance = %.2f mm", 1e3 * f.gap_m, 1e3 * f.required_gap_m);
    case FailureKind::not_lifted: return "object " + f.object + " was not lifted";
    case FailureKind::table_empty: return "the table is empty";
    case FailureKind::nothing_lifted: return "nothing was lifted";
    case FailureKind::dropped: return "everything lifted fell before the bin";
    case FailureKind::robot_missed: return "the robot reported that nothing reached the bin";
    case FailureKind::nothing_gone: return "no object was gone from the table after the step";
    case FailureKind::push_lands: return "the closed jaws of the push land on object " + f.object;
    case FailureKind::model_error: return "MuJoCo could not build the model: " + f.detail;
    case FailureKind::left_out: return "object " + f.object + " is in reach but was left out of the model";
    case FailureKind::broken: return f.detail;
    case FailureKind::mujoco_error: return "MuJoCo error: " + f.detail;
    case FailureKind::out_of_memory: return "out of memory";
    case FailureKind::unspecified: return f.detail;
  }
  return f.detail;
}

void SimulationResult::set_failure(Failure f) {
  reason = describe(f);
  failure = std::move(f);
}

void Execution::set_failure(Failure f) {
  reason = describe(f);
  failure = std::move(f);
}

}  // namespace mog::physics
