#include "mog/pick/clearing_cover.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>

namespace mog::pick {

namespace {

// largest first, then the most likely to succeed, then by members.
bool before(const ScoredGroup& a, const ScoredGroup& b) {
  if (a.group.size() != b.group.size()) return a.group.size() > b.group.size();
  if (a.success != b.success) return a.success > b.success;
  return a.group < b.group;
}

// the position of object `i` among a component's sorted `objects`.
std::size_t local_index(const std::vector<std::size_t>& objects, std::size_t i) {
  return static_cast<std::size_t>(std::lower_bound(objects.begin(), objects.end(), i) - objects.begin());
}

// of two covers, the better: fewer grasps, then the larger log-product of successes.
struct Value {
  std::size_t grasps = 0;
  double log_success = 0.0;
  bool better_than(const Value& o) const {
    return grasps != o.grasps ? grasps < o.grasps : log_success > o.log_success;
  }
};

// The exact search over one component of n <= kMaxExactCover objects: groups as bit
// masks of the component's objects, the cover built by always covering the lowest
// object not yet covered (each cover is visited once).
static_assert(kMaxExactCover < 32, "a component's objects are bits of a 32-bit mask");

class ExactCover {
 public:
  ExactCover(std::size_t n, std::vector<std::uint32_t> masks, std::vector<double> log_success)
      : full_((1u << n) - 1u), masks_(std::move(masks)), log_success_(std::move(log_success)) {}

  // the chosen groups' indices, or nullopt when the search needs more than kMaxCoverStates
  // sets of covered objects.
  std::optional<std::vector<std::size_t>> solve() {
    value(0);
    if (exhausted_) return std::nullopt;
    std::vector<std::size_t> chosen;
    for (std::uint32_t covered = 0; covered != full_;) {
      const Entry& e = memo_.at(covered);
      if (e.group == kSingle) {
        covered |= lowest_free(covered);
      } else {
        chosen.push_back(e.group);
        covered |= masks_[e.group];
      }
    }
    return chosen;
  }

 private:
  static constexpr std::size_t kSingle = static_cast<std::size_t>(-1);
  struct Entry {
    Value value;
    std::size_t group = kSingle;
  };

  static std::uint32_t lowest_free(std::uint32_t covered) { return ~covered & (covered + 1u); }

  Value value(std::uint32_t covered) {
    if (covered == full_ || exhausted_) return {};
    if (const auto it = memo_.find(covered); it != memo_.end()) return it->second.value;
    if (memo_.size() >= kMaxCoverStates) {
      exhausted_ = true;
      return {};
    }
    const std::uint32_t o = lowest_free(covered);
    Entry best;
    best.value = value(covered | o);
    ++best.value.grasps;
    for (std::size_t g = 0; g < masks_.size(); ++g) {
      if ((masks_[g] & o) == 0 || (masks_[g] & covered) != 0) continue;
      Value v = value(covered | masks_[g]);
      ++v.grasps;
      v.log_success += log_success_[g];
      if (v.better_than(best.value)) best = {v, g};
    }
    memo_.emplace(covered, best);
    return best.value;
  }

  std::uint32_t full_;
  std::vector<std::uint32_t> masks_;
  std::vector<double> log_success_;
  std::unordered_map<std::uint32_t, Entry> memo_;
  bool exhausted_ = false;
};

// largest first, each group that shares no object with those taken before it.
void greedy_cover(const std::vector<ScoredGroup>& sorted, const std::vector<std::size_t>& mine,
                  const std::vector<std::size_t>& objects, std::vector<ScoredGroup>& cover) {
  std::vector<bool> taken(objects.size(), false);
  for (const std::size_t k : mine) {
    const ObjectGroup& g = sorted[k].group;
    if (std::any_of(g.begin(), g.end(), [&](std::size_t i) { return taken[local_index(objects, i)]; })) continue;
    for (const std::size_t i : g) taken[local_index(objects, i)] = true;
    cover.push_back(sorted[k]);
  }
}

}  // namespace

std::vector<ScoredGroup> score_sub_groups(const model::Scene& scene, const plan::PlannerOptions& planner,
                                          const physics::PhysicsOptions& physics,
                                          const std::function<bool(const ObjectGroup&)>& skip) {
  std::vector<ScoredGroup> scored;
  for (ObjectGroup& g : create_sub_groups(scene, scene.gripper().opening_m, kMaxSubGroupSize, kMaxCoverGroups)) {
    if (skip && skip(g)) continue;
    const std::optional<double> p = plan::predict_grasp(scene, g, planner, physics);
    if (p && *p >= kCoverMinSuccess) scored.push_back({std::move(g), *p});
  }
  return scored;
}

std::vector<ScoredGroup> fewest_grasps_cover(std::span<const ScoredGroup> groups) {
  std::vector<ScoredGroup> sorted(groups.begin(), groups.end());
  std::erase_if(sorted, [](const ScoredGroup& g) { return g.group.size() < 2; });
  std::sort(sorted.begin(), sorted.end(), before);
  // the components: objects linked by a common group (union-find over the objects held).
  std::map<std::size_t, std::size_t> parent;
  const auto find = [&](std::size_t x) {
    while (parent.at(x) != x) x = parent[x] = parent.at(parent.at(x));
    return x;
  };
  for (const ScoredGroup& g : sorted) {
    for (const std::size_t i : g.group) parent.emplace(i, i);
    for (const std::size_t i : g.group) {
      const std::size_t a = find(g.group.front());
      const std::size_t b = find(i);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::map<std::size_t, std::vector<std::size_t>> members;  // root -> its objects, ascending
  for (const auto& [i, p] : parent) members[find(i)].push_back(i);
  std::map<std::size_t, std::vector<std::size_t>> groups_of;  // root -> its groups, in `sorted` order
  for (std::size_t k = 0; k < sorted.size(); ++k) groups_of[find(sorted[k].group.front())].push_back(k);

  std::vector<ScoredGroup> cover;
  for (const auto& [root, objects] : members) {
    const std::vector<std::size_t>& mine = groups_of[root];
    if (objects.size() > kMaxExactCover) {
      greedy_cover(sorted, mine, objects, cover);
      continue;
    }
    std::vector<std::uint32_t> masks;
    std::vector<double> logs;
    for (const std::size_t k : mine) {
      std::uint32_t m = 0;
      for (const std::size_t i : sorted[k].group) {
        m |= 1u << local_index(objects, i);
      }
      masks.push_back(m);
      logs.push_back(std::log(std::max(sorted[k].success, 1e-300)));
    }
    const std::optional<std::vector<std::size_t>> exact =
        ExactCover(objects.size(), std::move(masks), std::move(logs)).solve();
    if (!exact) {
      greedy_cover(sorted, mine, objects, cover);
      continue;
    }
    for (const std::size_t g : *exact) cover.push_back(sorted[mine[g]]);
  }
  std::sort(cover.begin(), cover.end(), before);
  return cover;
}

}  // namespace mog::pick
