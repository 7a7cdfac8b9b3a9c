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

}  // namespace mog::pick
