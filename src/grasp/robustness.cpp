#include "mog/grasp/robustness.hpp"

#include <array>
#include <cassert>

#include "mog/model/observation.hpp"

namespace mog::grasp {

RobustnessEstimator::RobustnessEstimator(const GraspEvaluator& nominal, const RobustnessOptions& options) {
  assert(options.samples <= kMaxRobustnessSamples);
  const std::vector<std::size_t> group(nominal.group().begin(), nominal.group().end());
  copies_ = model::perturbed_scenes(nominal.scene(), options.sigma, options.samples, options.seed);
  evaluators_.reserve(copies_.size());
  extractors_.reserve(copies_.size());
  for (const model::Scene& copy : copies_) {
    evaluators_.emplace_back(copy, group, nominal.conditions());
    extractors_.emplace_back(evaluators_.back());
  }
}

double RobustnessEstimator::expected_success(const Grasp& g, const SuccessModel& model) const {
  if (evaluators_.empty()) return 0.0;
  std::vector<double> areas(evaluators_.front().group().size());
  double sum = 0.0;
  for (std::size_t k = 0; k < evaluators_.size(); ++k) {
    const ConditionResult r = evaluators_[k].evaluate(g, areas);
    if (r.reason == Reason::admissible) sum += model.predict(extractors_[k].features(g, r, areas));
  }
  return sum / static_cast<double>(evaluators_.size());
}

double RobustnessEstimator::expected_success_without_landing(const Grasp& g, const SuccessModel& model) const {
  std::vector<double> areas(evaluators_.empty() ? 0 : evaluators_.front().group().size());
  double sum = 0.0;
  std::size_t free = 0;
  for (std::size_t k = 0; k < evaluators_.size(); ++k) {
    const ConditionResult r = evaluators_[k].evaluate(g, areas);
    if (r.collision) continue;
    ++free;
    if (r.reason == Reason::admissible) sum += model.predict(extractors_[k].features(g, r, areas));
  }
  return free > 0 ? sum / static_cast<double>(free) : 0.0;
}

double RobustnessEstimator::admissible_share(const Grasp& g) const {
  if (evaluators_.empty()) return 0.0;
  std::size_t admissible = 0;
  for (const GraspEvaluator& ev : evaluators_) admissible += ev.evaluate(g).reason == Reason::admissible ? 1u : 0u;
  return static_cast<double>(admissible) / static_cast<double>(evaluators_.size());
}

}  // namespace mog::grasp
