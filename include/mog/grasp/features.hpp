#pragma once
// What the predicted-success ranking knows about a candidate: margins of the two
// necessary conditions and where the group's objects sit in the gripper, all computed
// from the scene without simulation (docs/design.md, "Ranking").

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "mog/grasp/candidates.hpp"

namespace mog::grasp {

/// Number of features of a candidate.
inline constexpr std::size_t kFeatureCount = 14;

/// The features' names, in the order of CandidateFeatures. Lengths in m, areas in m^2,
/// angles in rad; "o_i" is object i's part inside S, t the coordinate across the closing
/// axis and s the one along it, in the grasp frame.
inline constexpr std::array<std::string_view, kFeatureCount> kFeatureNames{
    "total_area",          // A_T
    "min_share",           // min over the group of A_i / area of object i
    "min_area",            // min A_i
    "diameter_margin",     // h0 - h_fmin
    "slack",               // opening - h_fmin
    "margin_over_slack",   // (h0 - h_fmin) / slack; 0 when slack is 0
    "centroid_margin",     // min over the group of plate_length / 2 - |t of object i's centroid|
    "across_extent_min",   // min over the group of the t extent of o_i / plate_length
    "along_fraction_min",  // min over the group of the s extent of o_i / the s extent of object i
    "group_size",          // objects in the group
    "h_fmin",              // sum of minimum final diameters
    "b_min",               // min(b_l, b_r) of eq. 4
    "b_max",               // max(b_l, b_r)
    "turn_max",            // max over the group of the angle from the axis to the object's nearest stable configuration
};

/// A candidate's features, in kFeatureNames order.
using CandidateFeatures = std::array<double, kFeatureCount>;

/// Computes features of candidates of one evaluator; caches what depends only on the
/// scene (object areas, stable configurations). Read-only after construction. Holds a
/// reference to the evaluator, which must outlive it.
class FeatureExtractor {
 public:
  explicit FeatureExtractor(const GraspEvaluator& evaluator);

  /// The features of `c`, a candidate of `set` (generated with this evaluator).
  [[nodiscard]] CandidateFeatures features(const CandidateSet& set, const Candidate& c) const;
  /// features(set, *candidates[j]) into out[j] (out.size() == candidates.size()); the
  /// same values, with what depends only on the orientation computed once per orientation.
  void features(const CandidateSet& set, std::span<const Candidate* const> candidates,
                std::span<CandidateFeatures> out) const;
  /// The features of grasp `g` whose conditions (by this evaluator) are `r`, with `areas`
  /// its A_i in group order.
  [[nodiscard]] CandidateFeatures features(const Grasp& g, const ConditionResult& r, std::span<const double> areas) const;

 private:
  // what the features of grasps at one orientation share.
  struct Orientation {
    double theta;      // rad
    geom::Vec2 axis;   // the unit closing axis
    double turn_max;   // the feature
  };
  [[nodiscard]] Orientation orientation(double theta) const;
  // the feature turn_max of a grasp at orientation theta (rad).
  [[nodiscard]] double turn_max(double theta) const;
  [[nodiscard]] CandidateFeatures features(const Grasp& g, const ConditionResult& r, std::span<const double> areas,
                                           const Orientation& o) const;

  const GraspEvaluator* ev_;
  std::vector<double> areas_;                      // per group object, m^2
  std::vector<geom::Vec2> centroids_;              // per group object, world frame
  std::vector<std::vector<double>> stable_angles_; // per group object: world angles of its stable configurations' normals
};

}  // namespace mog::grasp
