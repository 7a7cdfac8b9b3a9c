#include "mog/pick/object_groups.hpp"

#include <algorithm>
#include <utility>

namespace mog::pick {

namespace {

// true when every member of `small` is in `big` (both sorted).
bool subset_of(const ObjectGroup& small, const ObjectGroup& big) {
  return std::includes(big.begin(), big.end(), small.begin(), small.end());
}

std::vector<geom::Vec2> centres_of(const model::Scene& scene) {
  std::vector<geom::Vec2> centres;
  centres.reserve(scene.size());
  for (const model::SceneObject& o : scene.objects()) centres.push_back(o.footprint().centroid());
  return centres;
}

// the largest distance between two centres of `g`.
double spread(const std::vector<geom::Vec2>& centres, const ObjectGroup& g) {
  double d = 0.0;
  for (std::size_t a = 0; a < g.size(); ++a) {
    for (std::size_t b = a + 1; b < g.size(); ++b) d = std::max(d, geom::norm(centres[g[a]] - centres[g[b]]));
  }
  return d;
}

}  // namespace

double group_radius(const model::Gripper& gripper) { return 0.5 * gripper.opening_m; }

std::vector<ObjectGroup> create_object_groups(const model::Scene& scene, double radius_m) {
  const std::size_t n = scene.size();
  const std::vector<geom::Vec2> centres = centres_of(scene);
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

std::vector<ObjectGroup> create_sub_groups(const model::Scene& scene, double diameter_m, std::size_t max_size,
                                           std::size_t max_groups) {
  const std::size_t n = scene.size();
  const std::vector<geom::Vec2> centres = centres_of(scene);
  std::vector<std::vector<bool>> near(n, std::vector<bool>(n, false));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) near[i][j] = i != j && geom::norm(centres[j] - centres[i]) <= diameter_m;
  }
  // every clique of 2..max_size objects, grown in increasing index order (each once).
  std::vector<ObjectGroup> groups;
  std::vector<ObjectGroup> frontier;
  for (std::size_t i = 0; i < n; ++i) frontier.push_back({i});
  for (std::size_t size = 2; size <= max_size && !frontier.empty(); ++size) {
    std::vector<ObjectGroup> grown;
    for (const ObjectGroup& g : frontier) {
      for (std::size_t j = g.back() + 1; j < n; ++j) {
        if (std::all_of(g.begin(), g.end(), [&](std::size_t i) { return near[i][j]; })) {
          ObjectGroup h = g;
          h.push_back(j);
          grown.push_back(std::move(h));
        }
      }
    }
    groups.insert(groups.end(), grown.begin(), grown.end());
    frontier = std::move(grown);
  }
  rank_sub_groups(scene, groups);
  if (groups.size() > max_groups) groups.resize(max_groups);
  return groups;
}

void rank_sub_groups(const model::Scene& scene, std::vector<ObjectGroup>& groups) {
  const std::vector<geom::Vec2> centres = centres_of(scene);
  // each group's spread once, then one sort by (size descending, spread, members).
  std::vector<std::pair<double, ObjectGroup>> keyed;
  keyed.reserve(groups.size());
  for (ObjectGroup& g : groups) keyed.emplace_back(spread(centres, g), std::move(g));
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
    if (a.second.size() != b.second.size()) return a.second.size() > b.second.size();
    if (a.first != b.first) return a.first < b.first;
    return a.second < b.second;
  });
  for (std::size_t k = 0; k < groups.size(); ++k) groups[k] = std::move(keyed[k].second);
}

std::vector<ObjectGroup> clusters(const model::Scene& scene, double distance_m) {
  const std::size_t n = scene.size();
  const std::vector<geom::Vec2> centres = centres_of(scene);
  std::vector<std::size_t> cluster_of(n, n);
  std::vector<ObjectGroup> out;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (cluster_of[seed] != n) continue;
    ObjectGroup c{seed};
    cluster_of[seed] = out.size();
    for (std::size_t k = 0; k < c.size(); ++k) {
      for (std::size_t j = 0; j < n; ++j) {
        if (cluster_of[j] == n && geom::norm(centres[j] - centres[c[k]]) <= distance_m) {
          cluster_of[j] = out.size();
          c.push_back(j);
        }
      }
    }
    std::sort(c.begin(), c.end());
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace mog::pick
