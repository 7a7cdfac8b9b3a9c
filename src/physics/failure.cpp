#include "mog/physics/failure.hpp"

#include "mog/physics/grasp_simulator.hpp"
#include "mog/physics/picking_cell.hpp"

#include <array>
#include <utility>

#include "mog/model/enum_names.hpp"

#include "strprintf.hpp"

namespace mog::physics {

namespace {

using K = FailureKind;
constexpr std::array<model::EnumName<FailureKind>, 19> kNames{{{K::none, "none"},
                                                                {K::jaws_land, "jaws_land"},
                                                                {K::out_of_reach, "out_of_reach"},
                                                                {K::escaped, "escaped"},
                                                                {K::not_in_line, "not_in_line"},
                                                                {K::gap_too_small, "gap_too_small"},
                                                                {K::not_lifted, "not_lifted"},
                                                                {K::table_empty, "table_empty"},
                                                                {K::nothing_lifted, "nothing_lifted"},
                                                                {K::dropped, "dropped"},
                                                                {K::robot_missed, "robot_missed"},
                                                                {K::nothing_gone, "nothing_gone"},
                                                                {K::push_lands, "push_lands"},
                                                                {K::model_error, "model_error"},
                                                                {K::left_out, "left_out"},
                                                                {K::broken, "broken"},
                                                                {K::mujoco_error, "mujoco_error"},
                                                                {K::out_of_memory, "out_of_memory"},
                                                                {K::unspecified, "unspecified"}}};

}  // namespace

std::string_view to_string(FailureKind k) { return model::name_of(kNames, k); }

std::optional<FailureKind> parse_failure_kind(std::string_view text) { return model::value_of(kNames, text); }

std::string failure_kind_names() { return model::names_of(kNames); }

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

Failure Failure::short_gap(FailureKind kind, double gap_m, double required_gap_m) {
  Failure f;
  f.kind = kind;
  f.gap_m = gap_m;
  f.required_gap_m = required_gap_m;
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
