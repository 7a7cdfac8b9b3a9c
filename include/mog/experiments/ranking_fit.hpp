#pragma once
// Fitting the predicted ranking's success model (grasp/success_model.hpp) to labelled
// candidates of the conditions experiment, with XGBoost (Debian's libxgboost), and the
// CSV form of those labelled candidates.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mog/experiments/conditions_experiment.hpp"
#include "mog/grasp/success_model.hpp"

namespace mog::experiments {

/// Gradient boosting of depth-limited trees on the logistic loss. Defaults measured in
/// docs/design.md ("Ranking"): deeper trees or more rounds did not plan better on
/// held-out seeds.
struct RankingFitOptions {
  std::size_t rounds = 200;       ///< trees
  std::size_t max_depth = 4;
  double learning_rate = 0.1;
  double subsample = 0.8;         ///< rows per tree
  double column_sample = 0.8;     ///< features per tree
  double min_child_weight = 5.0;  ///< least hessian sum in a leaf
  std::uint64_t seed = 1;         ///< of the row and feature samples (one thread: deterministic)
};

/// What the fit saw.
struct RankingFit {
  grasp::SuccessModel model;
  std::size_t samples = 0;    ///< admissible, conclusive candidates fitted on
  std::size_t successes = 0;
  double log_loss = 0.0;      ///< mean on the fitted samples
};

/// Fits on the admissible candidates with a conclusive verdict (success 1, failure 0).
/// `about` is stored in the model (the training command and data). Throws InputError
/// (source "--data") when there is nothing to fit, and std::runtime_error with XGBoost's
/// message when it fails.
RankingFit fit_success_model(std::span<const LabelledCandidate> data, const RankingFitOptions& options,
                             std::string about);

/// One line per candidate: objects,scene,candidate,admissible,verdict, then the features
/// by kFeatureNames, numbers written exactly.
std::string labelled_candidates_to_csv(std::span<const LabelledCandidate> data);

/// Reads that CSV back. Throws InputError(source, "line N", ...) on a wrong header or
/// value.
std::vector<LabelledCandidate> parse_labelled_candidates_csv(std::string_view text, const std::string& source);

}  // namespace mog::experiments
