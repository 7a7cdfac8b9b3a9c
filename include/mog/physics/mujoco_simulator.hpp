#pragma once
// The MuJoCo implementation of GraspSimulator (MuJoCo 2.2, C API). Only src/physics
// includes MuJoCo's headers.

#include <memory>
#include <span>

#include "mog/geom/vec2.hpp"
#include "mog/model/scene.hpp"
#include "mog/physics/grasp_simulator.hpp"

namespace mog::physics {

/// Builds one MuJoCo model of the scene and gripper, shared read-only by every
/// simulation; each simulating thread gets its own mjData.
///
/// `focus_W`: world points where grasp centres will lie (a group's vertices, or one grasp
/// centre). Objects farther than the gripper's reach plus options.neighbourhood_m from
/// their convex hull are left out of the model and stay where they are. Empty: every
/// object is simulated.
///
/// Never throws for a model MuJoCo refuses: every simulation of such a simulator is then
/// inconclusive, with MuJoCo's message as the reason.
std::unique_ptr<GraspSimulator> make_mujoco_simulator(const model::Scene& scene, const PhysicsOptions& options = {},
                                                      std::span<const geom::Vec2> focus_W = {});

}  // namespace mog::physics
