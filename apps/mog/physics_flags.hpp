#pragma once
// The flags of the physics check, bound to physics::PhysicsOptions: --physics (a preset),
// then --criterion and --object-model over it.

#include <CLI/CLI.hpp>

#include <optional>

#include "mog/physics/grasp_simulator.hpp"

namespace mog::cli {

/// What the picking commands need to know of the physics flags given: multi+push has its
/// own friction model by default (pick::PickingOptions::friction_model), which sets the
/// criterion.
struct PhysicsChoice {
  std::optional<physics::FrictionModel> friction_model;  ///< --friction-model, when given
  bool criterion = false;                                 ///< whether --criterion was given
};

/// --physics PRESET sets the whole of `physics` to the preset (mog: PhysicsOptions{}, the
/// default; reference: the paper's released script); --friction-model applies
/// physics::with_friction_model; --criterion and --object-model then override its fields,
/// whatever their order on the command line. With `chosen` (the picking commands) the
/// flags given are also recorded there.
void add_physics_flags(CLI::App& cmd, physics::PhysicsOptions& physics, PhysicsChoice* chosen = nullptr);

}  // namespace mog::cli
