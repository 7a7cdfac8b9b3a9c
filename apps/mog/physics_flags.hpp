#pragma once
// The flags of the physics check, bound to physics::PhysicsOptions: --physics (a preset),
// then --criterion and --object-model over it.

#include <CLI/CLI.hpp>

#include "mog/physics/grasp_simulator.hpp"

namespace mog::cli {

/// --physics PRESET sets the whole of `physics` to the preset (mog: PhysicsOptions{}, the
/// default; reference: the paper's released script); --criterion and --object-model then
/// override its fields, whatever their order on the command line.
void add_physics_flags(CLI::App& cmd, physics::PhysicsOptions& physics);

}  // namespace mog::cli
