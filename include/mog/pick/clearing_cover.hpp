#pragma once
// The multi+push mode's choice of group (docs/picking.md, "Fewest grasps"): of the groups
// the analytic stage expects a grasp for, the exact cover of the table by groups and
// single objects with the fewest groups, so that a large group is not taken where it
// leaves its neighbours to be picked one by one.

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "mog/model/scene.hpp"
#include "mog/physics/grasp_simulator.hpp"
#include "mog/pick/object_groups.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::pick {

/// A group of two or more objects and the analytic stage's estimate of its grasp's
/// success (plan::predict_grasp).
struct ScoredGroup {
  ObjectGroup group;
  double success = 1.0;
};

/// The multi+push mode counts a group in its cover when the analytic stage predicts its
/// grasp to succeed with at least this probability (docs/picking.md, "Fewest grasps").
inline constexpr double kCoverMinSuccess = 0.5;
/// Sub-groups scored per observation for the cover (the densest tables have a few hundred).
inline constexpr std::size_t kMaxCoverGroups = 2048;

/// Components larger than this are covered greedily, largest group first: the exact
/// search visits up to 2^n sets of picked objects.
inline constexpr std::size_t kMaxExactCover = 24;
/// So is a component whose exact search would visit more sets of covered objects than
/// this (a dense heap; the paper's tables need a few hundred at most).
inline constexpr std::size_t kMaxCoverStates = std::size_t{1} << 18;

/// The sub-groups of `scene` (create_sub_groups with the gripper's opening, at most
/// kMaxCoverGroups) that the analytic stage (plan::predict_grasp) predicts to succeed with
/// at least kCoverMinSuccess, with that prediction; those `skip` holds true for are not
/// scored. In create_sub_groups' order.
std::vector<ScoredGroup> score_sub_groups(const model::Scene& scene, const plan::PlannerOptions& planner,
                                          const physics::PhysicsOptions& physics,
                                          const std::function<bool(const ObjectGroup&)>& skip = {});

/// The groups of a fewest-grasps cover of the objects `groups` hold: a set of disjoint
/// groups of `groups` such that these groups plus one single-object grasp for every
/// object they leave out clear those objects in the fewest grasps; among such covers, the
/// one whose groups' successes have the largest product (a single's counted as sure).
/// Objects linked by no group are covered apart (components); a component of more than
/// kMaxExactCover objects, or whose search exceeds kMaxCoverStates, greedily. Returned largest first, then most likely to succeed,
/// then in lexicographic order of their members; the singles are not listed.
/// Deterministic; the order of `groups` does not matter.
std::vector<ScoredGroup> fewest_grasps_cover(std::span<const ScoredGroup> groups);

}  // namespace mog::pick
