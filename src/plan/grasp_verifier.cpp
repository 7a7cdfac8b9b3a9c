#include "mog/plan/grasp_verifier.hpp"

#include <exception>
#include <thread>

#include "mog/model/observation.hpp"
#include "mog/physics/mujoco_simulator.hpp"

namespace mog::plan {

GraspVerifier::GraspVerifier(std::vector<std::unique_ptr<physics::GraspSimulator>> copies)
    : copies_(std::move(copies)) {}

std::size_t GraspVerifier::held(const grasp::Grasp& g, std::span<const std::size_t> group, std::size_t threads) const {
  std::vector<char> success(copies_.size(), 0);
  std::vector<std::exception_ptr> errors(copies_.size());
  const std::size_t workers = std::max<std::size_t>(1, std::min(threads, copies_.size()));
  const auto work = [&](std::size_t first) {
    for (std::size_t k = first; k < copies_.size(); k += workers) {
      try {
        success[k] = copies_[k]->simulate(g, group).verdict == physics::Verdict::success ? 1 : 0;
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work, t);
    work(0);
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  std::size_t n = 0;
  for (const char s : success) n += s != 0 ? 1u : 0u;
  return n;
}

std::unique_ptr<GraspVerifier> make_mujoco_verifier(const model::Scene& scene, std::span<const std::size_t> group,
                                                    const model::PoseSigma& sigma, std::size_t copies,
                                                    std::uint64_t seed, const physics::PhysicsOptions& physics) {
  std::vector<std::unique_ptr<physics::GraspSimulator>> sims;
  for (const model::Scene& copy : model::perturbed_scenes(scene, sigma, copies, seed)) {
    std::vector<geom::Vec2> focus;
    for (const std::size_t i : group) {
      const auto v = copy.object(i).footprint().vertices();
      focus.insert(focus.end(), v.begin(), v.end());
    }
    sims.push_back(physics::make_mujoco_simulator(copy, physics, focus));
  }
  return std::make_unique<GraspVerifier>(std::move(sims));
}

}  // namespace mog::plan
