#pragma once
// The flags of the physics check, bound to physics::PhysicsOptions: --physics (a preset),
// then --criterion and --object-model over it.

#include <CLI/CLI.hpp>

#include <optional>

#include "mog/physics/grasp_simulator.hpp"

namespace mog::cli {

/// --physics PRESET sets the whole of `physics` to the preset (mog: PhysicsOptions{}, the
/// default; reference: the paper's released script); --criterion and --object-model then
/// override its fields, whatever their order on the command line.
/// --friction-model applies physics::with_friction_model to `physics`, and also records
/// the model given in `*chosen` when that is not null (the picking commands, whose
/// multi+push mode has its own default: pick::PickingOptions::friction_model).
void add_physics_flags(CLI::App& cmd, physics::PhysicsOptions& physics,
                       std::optional<physics::FrictionModel>* chosen = nullptr);

}  // namespace mog::cli
