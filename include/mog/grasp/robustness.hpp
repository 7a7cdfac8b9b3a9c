#pragma once
// How likely a grasp succeeds when the observed poses are off by the camera's error: the
// success model's prediction averaged over tables that could lie behind the observation
// (perturbed copies of the scene), counting a copy on which the grasp fails a necessary
// condition (or collides) as a failure.

#include <cstdint>
#include <vector>

#include "mog/grasp/conditions.hpp"
#include "mog/grasp/features.hpp"
#include "mog/grasp/success_model.hpp"
#include "mog/model/pose_noise.hpp"
#include "mog/model/scene.hpp"

namespace mog::grasp {

/// Options of the estimate.
struct RobustnessOptions {
  model::PoseSigma sigma = model::kCameraPoseSigma;  ///< the observation's pose error
  /// Perturbed copies; every candidate is checked on the same copies, so candidates
  /// compare without sampling noise between them.
  std::size_t samples = 32;
  std::uint64_t seed = 0;  ///< of the copies' draws
};

/// Largest sample count accepted.
inline constexpr std::size_t kMaxRobustnessSamples = 100000;

/// Perturbed copies of one scene and group (model::perturbed_scenes). Read-only after
/// construction: its methods may be called from several threads. Not copyable (the
/// copies' evaluators point into its scenes).
class RobustnessEstimator {
 public:
  RobustnessEstimator(const GraspEvaluator& nominal, const RobustnessOptions& options);
  RobustnessEstimator(const RobustnessEstimator&) = delete;
  RobustnessEstimator& operator=(const RobustnessEstimator&) = delete;
  ~RobustnessEstimator() = default;

  /// The mean over the copies of model.predict(features of `g` on the copy), 0 for a
  /// copy on which `g` is not admissible. In [0, 1).
  [[nodiscard]] double expected_success(const Grasp& g, const SuccessModel& model) const;

  /// The same mean over only the copies on which the open jaws at `g` land on no object
  /// (0 when they land on every copy): the success given that the jaws land in free
  /// space, for a ranking that weighs the landing risk itself (landing_risk.hpp).
  [[nodiscard]] double expected_success_without_landing(const Grasp& g, const SuccessModel& model) const;

  /// The share (0 to 1) of the copies on which `g` is admissible.
  [[nodiscard]] double admissible_share(const Grasp& g) const;

  [[nodiscard]] std::size_t samples() const { return copies_.size(); }

 private:
  std::vector<model::Scene> copies_;
  std::vector<GraspEvaluator> evaluators_;  // per copy
  std::vector<FeatureExtractor> extractors_;  // per copy
};

}  // namespace mog::grasp
