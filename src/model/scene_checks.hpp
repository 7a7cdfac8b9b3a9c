#pragma once
// The checks of Scene::make, shared with the observation resolver (observation.cpp).

#include <span>
#include <string>
#include <vector>

#include "mog/geom/polygon_ops.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/scene.hpp"

namespace mog::model {

/// Everything Scene::make checks except overlaps: the gripper, the object count, ids,
/// pose bounds and shapes. Throws InputError with a path such as "objects[3].id".
void validate_scene_parts(std::span<const SceneObject> objects, const Gripper& gripper);

/// Two objects (first < second, scene indices) and the smallest translation of the
/// second that separates them.
struct OverlappingPair {
  std::size_t first = 0;
  std::size_t second = 0;
  geom::MinimumTranslation translation;
};

/// Every pair whose penetration depth exceeds `above_m` (m), ordered by (first, second).
std::vector<OverlappingPair> overlapping_pairs(std::span<const SceneObject> objects, double above_m);

/// "objects[j]: object "b" overlaps object "a" (objects[i]) by D m" + `limit`.
InputError overlap_error(std::span<const SceneObject> objects, const OverlappingPair& pair, const std::string& limit);

}  // namespace mog::model
