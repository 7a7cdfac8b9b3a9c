#pragma once
// Verification of a planned grasp against the observation's pose error: the grasp is
// simulated on a few copies of the scene whose poses are perturbed by the pose sigma
// (PlannerOptions::pose_sigma), so a grasp that only holds on the exact observed poses
// is not returned when a sturdier one exists.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "mog/grasp/grasp.hpp"
#include "mog/model/pose_noise.hpp"
#include "mog/model/scene.hpp"
#include "mog/physics/grasp_simulator.hpp"

namespace mog::plan {

/// Simulators of perturbed copies of one scene. Read-only after construction; held() may
/// be called from several threads. Not copyable.
class GraspVerifier {
 public:
  /// Takes simulators of the copies (of scenes with the same objects, in the same order).
  explicit GraspVerifier(std::vector<std::unique_ptr<physics::GraspSimulator>> copies);
  GraspVerifier(const GraspVerifier&) = delete;
  GraspVerifier& operator=(const GraspVerifier&) = delete;
  ~GraspVerifier() = default;

  /// On how many copies `g` succeeds for `group` (scene indices). Simulates up to
  /// `threads` copies at once; the count does not depend on it.
  [[nodiscard]] std::size_t held(const grasp::Grasp& g, std::span<const std::size_t> group, std::size_t threads = 1) const;

  [[nodiscard]] std::size_t copies() const { return copies_.size(); }

 private:
  std::vector<std::unique_ptr<physics::GraspSimulator>> copies_;
};

/// A verifier with a MuJoCo simulator of each of model::perturbed_scenes(scene, sigma,
/// copies, seed), each around `group`.
std::unique_ptr<GraspVerifier> make_mujoco_verifier(const model::Scene& scene, std::span<const std::size_t> group,
                                                    const model::PoseSigma& sigma, std::size_t copies,
                                                    std::uint64_t seed, const physics::PhysicsOptions& physics = {});

}  // namespace mog::plan
