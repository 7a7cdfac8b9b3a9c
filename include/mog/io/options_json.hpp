#pragma once
// Options of candidate generation and of the physics check as JSON, both ways: what a
// results folder records of them (io/results_folder.hpp). Every field is written, so two
// runs whose options differ in anything that decides a result never compare equal.

#include <optional>
#include <string>

#include "mog/grasp/candidates.hpp"
#include "mog/grasp/ranking.hpp"
#include "mog/io/json_read.hpp"
#include "mog/model/pose_noise.hpp"
#include "mog/physics/grasp_simulator.hpp"

namespace mog::io {

/// A pose error's standard deviations as [sxy, stheta] (m, rad), both ways; reading checks
/// them as model::validate_pose_sigma does, errors naming `path`.
Json pose_sigma_to_json(const model::PoseSigma& s);
model::PoseSigma pose_sigma_from_json(const Json& j, const std::string& path);

/// A ranking's name ("area", "predicted") as recorded in options; InputError naming
/// `path` for anything else.
grasp::Ranking ranking_from_json(const Json& j, const std::string& path);

/// {"scheme": "grid", "positions": 70, "orientations": 7, "seed": 0}.
Json candidate_options_to_json(const grasp::CandidateOptions& o);
/// The inverse; absent fields keep their defaults. Throws InputError at `path`.
grasp::CandidateOptions candidate_options_from_json(const Json& j, const std::string& path);

/// Every field of PhysicsOptions under its member's name, the criterion as text.
Json physics_options_to_json(const physics::PhysicsOptions& o);
/// The inverse; absent fields keep their defaults. Throws InputError at `path`.
physics::PhysicsOptions physics_options_from_json(const Json& j, const std::string& path);

/// A picking run's friction model (pick::PickingOptions::friction_model): its name, or
/// null when unset (the mode's).
Json friction_model_to_json(const std::optional<physics::FrictionModel>& model);
/// The friction model of the field `field` at `path`: null is unset (the mode's); no
/// field (files written before multi+push had a model of its own) is frictionless, as
/// those runs planned. InputError naming `path` for another value.
std::optional<physics::FrictionModel> friction_model_from_json(const Json* field, const std::string& path);

}  // namespace mog::io
