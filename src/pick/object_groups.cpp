#include "mog/pick/object_groups.hpp"

#include <algorithm>

namespace mog::pick {

namespace {

// true when every member of `small` is in `big` (both sorted).
bool subset_of(const ObjectGroup& small, const ObjectGroup& big) {
  return std::includes(big.begin(), big.end(), small.begin(), small.end());
}

}  // namespace

double group_radius(const model::Gripper& gripper) { return 0.5 * gripper.opening_m; }

std::vector<ObjectGroup> create_object_groups(const model::Scene& scene, double radius_m) {
  const std::size_t n = scene.size();
  std::vector<geom::Vec2> centres;
  centres.reserve(n);
  for (const model::SceneObject& o : scene.objects()) centres.push_back(o.footprint().centroid());
  std::vector<ObjectGroup> around(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (geom::norm(centres[j] - centres[i]) <= radius_m) around[i].push_back(j);  // sorted: j increases
    }
  }
  std::vector<ObjectGroup> groups;
  for (std::size_t i = 0; i < n; ++i) {
    const ObjectGroup& g = around[i];
    if (g.size() < 2) continue;
    bool keep = true;
    for (std::size_t k = 0; k < n && keep; ++k) {
      if (k == i) continue;
      const ObjectGroup& other = around[k];
      // a strict superset, or the same group spawned by an earlier object.
      if (other.size() > g.size() && subset_of(g, other)) keep = false;
      if (k < i && other == g) keep = false;
    }
    if (keep) groups.push_back(g);
  }
  for (std::size_t i = 0; i < n; ++i) groups.push_back({i});
  return groups;
}

void rank_object_groups(std::vector<ObjectGroup>& groups) {
  std::stable_sort(groups.begin(), groups.end(), [](const ObjectGroup& a, const ObjectGroup& b) {
    if (a.size() != b.size()) return a.size() > b.size();
    return a < b;
  });
}

}  // namespace mog::pick
