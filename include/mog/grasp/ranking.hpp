#pragma once
// The order in which a planner tries candidates (RankGraspCands, paper sec. 6.2, and
// mog's default): the paper's total intersection area, or the success probability a
// fitted model predicts (docs/design.md, "Ranking").

#include <cstdint>
#include <optional>
#include <string_view>

#include "mog/grasp/candidates.hpp"
#include "mog/grasp/robustness.hpp"
#include "mog/grasp/success_model.hpp"

namespace mog::grasp {

enum class Ranking : std::uint8_t {
  /// The paper's: A_T descending, ties by generation index (used by its experiments).
  area,
  /// mog's default: admissible candidates by the success probability the model predicts
  /// from their features, descending (ties by A_T order); then the others, which fail a
  /// necessary condition, in A_T order. A candidate with a landing risk is ordered by
  /// its predicted success times (1 - landing risk): the chance that the jaws land in
  /// free space and the grasp then holds.
  predicted,
};

/// "area", "predicted".
std::string_view to_string(Ranking r);
std::optional<Ranking> parse_ranking(std::string_view text);

struct RankingOptions {
  Ranking ranking = Ranking::predicted;
  /// The model of the predicted ranking; nullptr: the built-in one. Must outlive the call.
  const SuccessModel* model = nullptr;
  /// The observation's pose error, for the predicted ranking: when given (and some pose
  /// is uncertain: this sigma, or objects' own, which override it), a candidate's
  /// predicted success is the model's prediction averaged over perturbed copies of the
  /// scene (RobustnessEstimator::expected_success) instead of on the scene itself.
  std::optional<RobustnessOptions> robustness;
  /// Admissible candidates whose landing_risk is above this are not predicted (a
  /// filtering planner never simulates them; it saves the copies' work): they follow the
  /// predicted candidates, in A_T order. 1: every admissible candidate is predicted.
  double max_landing_risk = 1.0;
};

/// Puts set.ranked (in A_T order, as generate_candidates leaves it) into the ranking's
/// order; the predicted ranking also sets each admissible candidate's predicted_success
/// (on the scene, or over perturbed copies with options.robustness; for a candidate
/// whose landing_risk is set, over the copies on which its jaws land in free space, as
/// the order weighs the landing risk itself). Deterministic.
void rank_candidates(const GraspEvaluator& evaluator, CandidateSet& set, const RankingOptions& options = {});

}  // namespace mog::grasp
