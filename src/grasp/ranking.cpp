#include "mog/grasp/ranking.hpp"

#include <algorithm>

namespace mog::grasp {

std::string_view to_string(Ranking r) {
  switch (r) {
    case Ranking::area: return "area";
    case Ranking::predicted: return "predicted";
  }
  return "unknown";
}

std::optional<Ranking> parse_ranking(std::string_view text) {
  for (const Ranking r : {Ranking::area, Ranking::predicted}) {
    if (to_string(r) == text) return r;
  }
  return std::nullopt;
}

void rank_candidates(const GraspEvaluator& ev, CandidateSet& set, const RankingOptions& options) {
  if (options.ranking == Ranking::area) return;
  const SuccessModel& model = options.model != nullptr ? *options.model : builtin_success_model();
  const FeatureExtractor extractor(ev);
  std::optional<RobustnessEstimator> copies;
  if (options.robustness && !options.robustness->sigma.exact()) copies.emplace(ev, *options.robustness);
  for (Candidate& c : set.ranked) {
    if (c.conditions.reason != Reason::admissible) continue;
    c.predicted_success = copies ? copies->expected_success(c.grasp, model) : model.predict(extractor.features(set, c));
  }
  // stable: equal predictions keep the A_T order; the inadmissible keep theirs, last.
  std::stable_sort(set.ranked.begin(), set.ranked.end(), [](const Candidate& a, const Candidate& b) {
    return a.predicted_success.value_or(-1.0) > b.predicted_success.value_or(-1.0);
  });
}

}  // namespace mog::grasp
