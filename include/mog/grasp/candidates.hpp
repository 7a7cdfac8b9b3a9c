#pragma once
// Grasp candidates over a group's convex hull (GenGraspCands) ranked by total
// intersection area (RankGraspCands), paper sec. 6.2.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "mog/grasp/conditions.hpp"

namespace mog::grasp {

/// How position samples cover the group's convex hull.
enum class PositionScheme : std::uint8_t {
  /// The paper's released protocol: the bounding box of the group's vertices split into a
  /// grid of about `num_positions` cells in the ratio 7 : 10 (7 x 10 = 70 by default, the
  /// larger count along the longer side); a cell centre is a sample when inside the hull.
  grid,
  /// `num_positions` points uniform in the hull (seeded rejection sampling).
  random,
};

std::string_view to_string(PositionScheme scheme);

/// Options of candidate generation. The defaults are the paper's (N_p <= 70, N_theta = 7).
struct CandidateOptions {
  PositionScheme scheme = PositionScheme::grid;
  std::size_t num_positions = 70;   ///< N_p: grid cells, or random samples
  std::size_t num_orientations = 7; ///< N_theta: evenly over [0, pi)
  std::uint64_t seed = 0;           ///< used by the random scheme only
  /// Beyond the paper: also close along each group object's narrowest direction
  /// (geom::narrowest_direction) and along the group's line (its two centres farthest
  /// apart), each where no direction listed lies within kSameOrientationRad, so that
  /// objects lying alike are squeezed face to face instead of up to pi / (2 N_theta)
  /// askew. Off in the paper's mode, on in multi+push (docs/picking.md, "The objects' own
  /// orientations").
  bool object_orientations = false;
};

/// Orientations closer than this (rad, modulo pi) count as one.
inline constexpr double kSameOrientationRad = 0.0175;

/// Largest N_p and N_theta accepted (a million candidates is already absurd).
inline constexpr std::size_t kMaxPositions = 100000;
inline constexpr std::size_t kMaxOrientations = 3600;

/// One candidate with its conditions; `index` is its place in generation order
/// (position-major, then orientation), the ranking's tie-break.
struct Candidate {
  Grasp grasp;
  ConditionResult conditions;
  std::uint32_t index = 0;
  /// The success probability the predicted ranking's model gives an admissible candidate
  /// (ranking.hpp); empty when not predicted.
  std::optional<double> predicted_success;
  /// The probability that the open jaws land on an object whose true pose is not the
  /// observed one (landing_risk.hpp); empty when no pose is uncertain or not computed.
  std::optional<double> landing_risk;
};

/// Generated and ranked candidates for one group.
struct CandidateSet {
  /// Collision-free candidates by total intersection area A_T, descending; ties by
  /// generation index. Candidates failing the conditions stay in (the planner filters).
  std::vector<Candidate> ranked;
  /// Candidates rejected for collision, in generation order.
  std::vector<Candidate> colliding;
  /// A_i of each candidate, group order: areas(c) for c in ranked or colliding.
  std::vector<double> area_table;
  std::size_t group_size = 0;
  double h_fmin = 0.0;
  std::size_t positions = 0;  ///< position samples kept

  [[nodiscard]] std::span<const double> areas(const Candidate& c) const {
    return {area_table.data() + static_cast<std::size_t>(c.index) * group_size, group_size};
  }
  [[nodiscard]] std::size_t generated() const { return ranked.size() + colliding.size(); }
};

/// Position samples (world frame) covering the convex hull of the group's vertices.
std::vector<geom::Vec2> position_samples(const GraspEvaluator& evaluator, const CandidateOptions& options);

/// The closing directions (rad, in [0, pi)) candidates are generated at: the N_theta
/// even ones, then, with object_orientations, each group object's narrowest direction in
/// group order and the group's line, each not within kSameOrientationRad of one already
/// listed.
std::vector<double> candidate_orientations(const GraspEvaluator& evaluator, const CandidateOptions& options);

/// GenGraspCands + RankGraspCands. Deterministic for given inputs and options.
CandidateSet generate_candidates(const GraspEvaluator& evaluator, const CandidateOptions& options = {});

/// Sorts candidates by A_T descending, ties by generation index (RankGraspCands).
void rank_by_total_area(std::span<Candidate> candidates);

}  // namespace mog::grasp
