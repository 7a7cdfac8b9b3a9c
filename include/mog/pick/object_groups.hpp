#pragma once
// Object groups of the picking algorithm (paper, Alg. 1, lines 3-4): CreateObjGroups and
// RankObjGroups.

#include <cstddef>
#include <vector>

#include "mog/model/scene.hpp"

namespace mog::pick {

/// Scene indices of objects the planner tries to grasp together, in increasing order.
using ObjectGroup = std::vector<std::size_t>;

/// CreateObjGroups: for each object, the group of every object whose centre (the centroid
/// of its footprint, world frame) lies within `radius_m` of that object's centre (the
/// distance at most radius_m). Then every group with more than one object that has a
/// superset in the list, or an identical copy earlier in it, is dropped; every object
/// keeps its single-object group. Groups come out in the order of the object that
/// spawned them (multi-object groups first, then the singles), each sorted.
std::vector<ObjectGroup> create_object_groups(const model::Scene& scene, double radius_m);

/// The paper's radius: half the gripper's maximum opening.
double group_radius(const model::Gripper& gripper);

/// RankObjGroups: largest group first; groups of equal size in lexicographic order of
/// their sorted scene indices, so the order is total and depends on nothing else.
void rank_object_groups(std::vector<ObjectGroup>& groups);

/// The multi+push mode's sub-groups: at most this many objects (the paper's robot planned
/// groups of up to 6) and this many groups per observation.
inline constexpr std::size_t kMaxSubGroupSize = 6;
inline constexpr std::size_t kMaxSubGroups = 64;

/// The sub-groups of the multi+push mode (docs/picking.md, "Sub-groups"): every set of 2
/// to `max_size` objects whose centres are pairwise at most `diameter_m` apart (with the
/// gripper's opening, the sets that could lie between the open jaws together). Each
/// centre-radius group of radius diameter_m / 2 is one of them. Each set sorted; the sets
/// in the order of rank_sub_groups. At most `max_groups` of them, the first in that order
/// (a dense heap would otherwise give exponentially many).
std::vector<ObjectGroup> create_sub_groups(const model::Scene& scene, double diameter_m, std::size_t max_size,
                                           std::size_t max_groups);

/// Largest first; of equal size the tightest first (the smallest largest distance between
/// two centres), then in lexicographic order of their scene indices.
void rank_sub_groups(const model::Scene& scene, std::vector<ObjectGroup>& groups);

/// Clusters: the connected components of the objects under "centres at most
/// `distance_m` apart", each sorted, in the order of their smallest index.
std::vector<ObjectGroup> clusters(const model::Scene& scene, double distance_m);

}  // namespace mog::pick
