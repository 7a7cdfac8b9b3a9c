#include "mog/grasp/ranking.hpp"

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "mog/grasp/landing_risk.hpp"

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

namespace {

// what(c) of each candidate c, in order, into `yes` where is(c) and into `no` (when it has
// room) where not; returns the count of the yes ones. Without a branch on is(c), which
// is unpredictable (the admissible candidates are scattered through the A_T order).
template <typename T>
std::size_t partition_into(std::span<Candidate> candidates, std::span<T> yes, std::span<T> no, const auto& what,
                           const auto& is) {
  std::size_t n_yes = 0;
  std::size_t n_no = 0;
  for (Candidate& c : candidates) {
    const T v = what(c);
    const bool y = is(c);
    yes[n_yes] = v;
    if (!no.empty()) no[n_no] = v;
    n_yes += y ? 1 : 0;
    n_no += y ? 0 : 1;
  }
  return n_yes;
}

}  // namespace

void rank_candidates(const GraspEvaluator& ev, CandidateSet& set, const RankingOptions& options) {
  if (options.ranking == Ranking::area) return;
  const SuccessModel& model = options.model != nullptr ? *options.model : builtin_success_model();
  const auto predicted = [&](const Candidate& c) {
    return c.conditions.reason == Reason::admissible && !(c.landing_risk && *c.landing_risk > options.max_landing_risk);
  };
  // the copies only when some candidate is predicted on them: the picking system ranks
  // many groups whose every grasp lands a jaw near a neighbour.
  std::optional<RobustnessEstimator> copies;
  // objects' own sigmas count (they override the scene-wide one in the copies).
  const bool uncertain = options.robustness && has_pose_uncertainty(ev.scene(), options.robustness->sigma);
  if (uncertain && std::any_of(set.ranked.begin(), set.ranked.end(), predicted)) copies.emplace(ev, *options.robustness);
  if (!copies) {
    // the features of every candidate predicted, then the model on all of them at once.
    std::vector<Candidate*> chosen(set.ranked.size());
    chosen.resize(partition_into<Candidate*>(set.ranked, chosen, {}, [&](Candidate& c) { return &c; }, predicted));
    if (!chosen.empty()) {
      std::vector<CandidateFeatures> features(chosen.size());
      FeatureExtractor(ev).features(set, chosen, features);
      std::vector<double> success(features.size());
      model.predict(features, success);
      for (std::size_t j = 0; j < chosen.size(); ++j) chosen[j]->predicted_success = success[j];
    }
  } else {
    for (Candidate& c : set.ranked) {
      if (!predicted(c)) continue;
      c.predicted_success = c.landing_risk ? copies->expected_success_without_landing(c.grasp, model)
                                           : copies->expected_success(c.grasp, model);
    }
  }
  // the chance of success: of landing in free space, then of holding. Without a landing
  // risk the factor is exactly 1, and the order is the predicted one.
  const auto key = [](const Candidate& c) {
    return c.predicted_success ? *c.predicted_success * (1.0 - c.landing_risk.value_or(0.0)) : -1.0;
  };
  // equal keys keep the A_T order; the candidates not predicted keep theirs, last. The
  // keys and their order first (by key, then place: a total order), then each candidate
  // copied once. The candidates not predicted (key -1) are in that order already: only
  // the predicted ones are sorted, then both runs merged.
  std::vector<double> keys(set.ranked.size());
  std::transform(set.ranked.begin(), set.ranked.end(), keys.begin(), key);
  std::vector<std::uint32_t> scored(set.ranked.size());
  std::vector<std::uint32_t> rest(set.ranked.size());
  const std::size_t n_scored = partition_into<std::uint32_t>(
      set.ranked, scored, rest, [&](const Candidate& c) { return static_cast<std::uint32_t>(&c - set.ranked.data()); },
      [](const Candidate& c) { return c.predicted_success.has_value(); });
  rest.resize(set.ranked.size() - n_scored);
  scored.resize(n_scored);
  const auto before = [&](std::uint32_t a, std::uint32_t b) { return keys[a] != keys[b] ? keys[a] > keys[b] : a < b; };
  std::sort(scored.begin(), scored.end(), before);
  std::vector<std::uint32_t> order(set.ranked.size());
  std::merge(scored.begin(), scored.end(), rest.begin(), rest.end(), order.begin(), before);
  std::vector<Candidate> sorted;
  sorted.reserve(order.size());
  for (const std::uint32_t i : order) sorted.push_back(set.ranked[i]);
  set.ranked = std::move(sorted);
}

}  // namespace mog::grasp
