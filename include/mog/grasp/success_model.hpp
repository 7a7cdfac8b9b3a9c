#pragma once
// A boosted-tree classifier of push-grasp success: from a candidate's features
// (features.hpp) the probability that the physics check succeeds. Fitted by
// `mog experiment fit-ranking` (experiments/ranking_fit.hpp) on labelled candidates of
// `mog experiment conditions`; the built-in model is data/models/success_model.txt.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mog/grasp/features.hpp"
#include "mog/grasp/flat_forest.hpp"

namespace mog::grasp {

/// A sum of regression trees on the features, squashed by the logistic function.
/// Copyable value type; read-only use is thread-safe.
class SuccessModel {
 public:
  /// One tree node (flat_forest.hpp); a leaf's value is its contribution to the log-odds.
  using Node = TreeNode;
  using Tree = std::vector<Node>;

  /// Validates: every split names a feature below kFeatureCount and children after
  /// itself within the tree (so every path ends in a leaf). Throws std::invalid_argument.
  SuccessModel(std::string about, double base_margin, std::vector<Tree> trees);

  /// Reads the text form (to_text). Throws InputError(source, "line N", ...) on anything
  /// malformed, and when the model's feature names are not kFeatureNames.
  static SuccessModel parse(std::string_view text, const std::string& source);

  /// The text form: a header line, "about ...", the feature names, the base margin, then
  /// each tree as "tree N" and N node lines ("split FEATURE THRESHOLD YES NO" or
  /// "leaf VALUE"), numbers written exactly (shortest round-trip form).
  [[nodiscard]] std::string to_text() const;

  /// log-odds of success: base_margin + the sum of each tree's leaf (in tree order, with
  /// the trees flattened: FlatForest).
  [[nodiscard]] double margin(const CandidateFeatures& f) const;
  /// Probability of success in (0, 1): the logistic of margin().
  [[nodiscard]] double predict(const CandidateFeatures& f) const;
  /// predict(f[j]) into out[j] (out.size() == f.size()); bit-identical, and faster per
  /// candidate than one at a time (FlatForest::sums).
  void predict(std::span<const CandidateFeatures> f, std::span<double> out) const;

  [[nodiscard]] const std::string& about() const { return about_; }
  [[nodiscard]] double base_margin() const { return base_margin_; }
  [[nodiscard]] const std::vector<Tree>& trees() const { return trees_; }

 private:
  std::string about_;
  double base_margin_ = 0.0;
  std::vector<Tree> trees_;
  FlatForest forest_;  // trees_, laid out for margin()
};

/// The model shipped with mog (data/models/success_model.txt, compiled in), parsed once.
const SuccessModel& builtin_success_model();

/// Its text.
std::string_view builtin_success_model_text();

}  // namespace mog::grasp
