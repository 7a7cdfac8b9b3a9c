#include "mog/io/options_json.hpp"

#include <algorithm>
#include <array>

#include "mog/model/input_error.hpp"

namespace mog::io {

namespace {

using physics::PhysicsOptions;

struct DoubleField {
  const char* name;
  double PhysicsOptions::*member;
};

// every double of PhysicsOptions, in declaration order.
constexpr std::array kPhysicsDoubles{
    DoubleField{"timestep_s", &PhysicsOptions::timestep_s},
    DoubleField{"lift_timestep_s", &PhysicsOptions::lift_timestep_s},
    DoubleField{"close_speed_mps", &PhysicsOptions::close_speed_mps},
    DoubleField{"object_density_kg_m3", &PhysicsOptions::object_density_kg_m3},
    DoubleField{"object_mass_kg", &PhysicsOptions::object_mass_kg},
    DoubleField{"jaw_mass_kg", &PhysicsOptions::jaw_mass_kg},
    DoubleField{"jaw_friction", &PhysicsOptions::jaw_friction},
    DoubleField{"table_friction", &PhysicsOptions::table_friction},
    DoubleField{"object_friction", &PhysicsOptions::object_friction},
    DoubleField{"object_lift_friction", &PhysicsOptions::object_lift_friction},
    DoubleField{"lift_height_m", &PhysicsOptions::lift_height_m},
    DoubleField{"lift_duration_s", &PhysicsOptions::lift_duration_s},
    DoubleField{"hold_duration_s", &PhysicsOptions::hold_duration_s},
    DoubleField{"max_close_duration_s", &PhysicsOptions::max_close_duration_s},
    DoubleField{"rest_speed_mps", &PhysicsOptions::rest_speed_mps},
    DoubleField{"rest_window_s", &PhysicsOptions::rest_window_s},
    DoubleField{"preposition_clearance_m", &PhysicsOptions::preposition_clearance_m},
    DoubleField{"line_tolerance_m", &PhysicsOptions::line_tolerance_m},
    DoubleField{"slip_tolerance_m", &PhysicsOptions::slip_tolerance_m},
    DoubleField{"neighbourhood_m", &PhysicsOptions::neighbourhood_m},
    DoubleField{"max_penetration_m", &PhysicsOptions::max_penetration_m},
    DoubleField{"frame_interval_s", &PhysicsOptions::frame_interval_s},
    DoubleField{"line_stop_window_s", &PhysicsOptions::line_stop_window_s},
    DoubleField{"line_stop_margin_m", &PhysicsOptions::line_stop_margin_m},
};

// after stop_on_escape: damped_jaws, fixed_close_duration_s, hollow_objects, kinematic_lift,
// then the line stop's two doubles (listed above with the others).

// A field added to PhysicsOptions changes its size: add it above (and to the JSON) so
// that results folders tell runs with different values apart.
struct PhysicsOptionsLayout {
  physics::SuccessCriterion criterion;
  bool planar_objects;
  double doubles[kPhysicsDoubles.size() - 2];
  bool stop_on_escape;
  bool damped_jaws;
  double fixed_close_duration_s;
  bool hollow_objects;
  bool kinematic_lift;
  double line_stop[2];
};
static_assert(sizeof(PhysicsOptions) == sizeof(PhysicsOptionsLayout),
              "PhysicsOptions has a field physics_options_to_json does not write");

[[noreturn]] void unknown(const std::string& key, const std::string& path, const std::string& expected) {
  throw InputError({}, path_key(path, key), "unknown field (expected one of: " + expected + ")");
}

}  // namespace

Json pose_sigma_to_json(const model::PoseSigma& s) { return Json::array({s.xy_m, s.theta_rad}); }

model::PoseSigma pose_sigma_from_json(const Json& j, const std::string& path) {
  const Json& a = require_array(j, path);
  if (a.size() != 2) throw InputError({}, path, "expected [sxy, stheta], got " + brief(j));
  const model::PoseSigma sigma{require_number(a[0], path_index(path, 0)), require_number(a[1], path_index(path, 1))};
  model::validate_pose_sigma(sigma, path);
  return sigma;
}

grasp::Ranking ranking_from_json(const Json& j, const std::string& path) {
  const std::optional<grasp::Ranking> r = grasp::parse_ranking(require_string(j, path));
  if (!r) throw InputError({}, path, "unknown ranking " + brief(j) + " (area, predicted)");
  return *r;
}

Json candidate_options_to_json(const grasp::CandidateOptions& o) {
  return Json{{"scheme", std::string(grasp::to_string(o.scheme))},
              {"positions", o.num_positions},
              {"orientations", o.num_orientations},
              {"object_orientations", o.object_orientations},
              {"seed", o.seed}};
}

grasp::CandidateOptions candidate_options_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j, {"scheme", "positions", "orientations", "object_orientations", "seed"}, path);
  grasp::CandidateOptions o;
  if (const Json* v = optional_field(j, "scheme")) {
    const std::string s = require_string(*v, path_key(path, "scheme"));
    if (s == grasp::to_string(grasp::PositionScheme::grid)) {
      o.scheme = grasp::PositionScheme::grid;
    } else if (s == grasp::to_string(grasp::PositionScheme::random)) {
      o.scheme = grasp::PositionScheme::random;
    } else {
      throw InputError({}, path_key(path, "scheme"), "must be \"grid\" or \"random\", got " + brief(*v));
    }
  }
  if (const Json* v = optional_field(j, "positions")) o.num_positions = require_uint(*v, path_key(path, "positions"));
  if (const Json* v = optional_field(j, "orientations")) {
    o.num_orientations = require_uint(*v, path_key(path, "orientations"));
  }
  if (const Json* v = optional_field(j, "object_orientations")) {
    o.object_orientations = require_bool(*v, path_key(path, "object_orientations"));
  }
  if (const Json* v = optional_field(j, "seed")) o.seed = require_uint(*v, path_key(path, "seed"));
  return o;
}

Json friction_model_to_json(const std::optional<physics::FrictionModel>& model) {
  return model ? Json(std::string(physics::to_string(*model))) : Json(nullptr);
}

std::optional<physics::FrictionModel> friction_model_from_json(const Json* field, const std::string& path) {
  if (field == nullptr) return physics::FrictionModel::frictionless;
  if (field->is_null()) return std::nullopt;
  const std::optional<physics::FrictionModel> m = physics::parse_friction_model(require_string(*field, path));
  if (!m) {
    throw InputError({}, path, "unknown friction model " + brief(*field) + " (" + physics::friction_model_names() + ")");
  }
  return m;
}

Json physics_options_to_json(const PhysicsOptions& o) {
  Json j = Json::object();
  j["criterion"] = std::string(physics::to_string(o.criterion));
  j["planar_objects"] = o.planar_objects;
  j["stop_on_escape"] = o.stop_on_escape;
  j["damped_jaws"] = o.damped_jaws;
  j["fixed_close_duration_s"] = o.fixed_close_duration_s;
  j["hollow_objects"] = o.hollow_objects;
  j["kinematic_lift"] = o.kinematic_lift;
  for (const DoubleField& f : kPhysicsDoubles) j[f.name] = o.*f.member;
  return j;
}

PhysicsOptions physics_options_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  PhysicsOptions o;
  std::string expected =
      "criterion, planar_objects, stop_on_escape, damped_jaws, fixed_close_duration_s, hollow_objects, kinematic_lift";
  for (const DoubleField& f : kPhysicsDoubles) expected += std::string(", ") + f.name;
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    const Json& value = item.value();
    const std::string at = path_key(path, key);
    if (key == "criterion") {
      const std::optional<physics::SuccessCriterion> c = physics::parse_criterion(require_string(value, at));
      if (!c) throw InputError({}, at, "must be one of " + physics::criterion_names() + ", got " + brief(value));
      o.criterion = *c;
    } else if (key == "planar_objects") {
      o.planar_objects = require_bool(value, at);
    } else if (key == "stop_on_escape") {
      o.stop_on_escape = require_bool(value, at);
    } else if (key == "damped_jaws") {
      o.damped_jaws = require_bool(value, at);
    } else if (key == "fixed_close_duration_s") {
      o.fixed_close_duration_s = require_number(value, at);
    } else if (key == "hollow_objects") {
      o.hollow_objects = require_bool(value, at);
    } else if (key == "kinematic_lift") {
      o.kinematic_lift = require_bool(value, at);
    } else {
      const auto f = std::find_if(kPhysicsDoubles.begin(), kPhysicsDoubles.end(),
                                  [&key](const DoubleField& d) { return key == d.name; });
      if (f == kPhysicsDoubles.end()) unknown(key, path, expected);
      o.*(f->member) = require_number(value, at);
    }
  }
  return o;
}

}  // namespace mog::io
