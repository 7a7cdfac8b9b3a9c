// The fewest-grasps cover against a brute-force oracle, and on the row that the
// largest-first order clears in one grasp more.

#include "mog/pick/clearing_cover.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mog::pick {
namespace {

using ::testing::ElementsAre;
using ::testing::Field;

// every object the groups hold.
std::set<std::size_t> objects_of(const std::vector<ScoredGroup>& groups) {
  std::set<std::size_t> s;
  for (const ScoredGroup& g : groups) s.insert(g.group.begin(), g.group.end());
  return s;
}

// grasps to clear `objects` with `cover`'s groups and singles.
std::size_t grasps(const std::vector<ScoredGroup>& cover, std::size_t objects) {
  std::size_t held = 0;
  for (const ScoredGroup& g : cover) held += g.group.size();
  return cover.size() + (objects - held);
}

double log_success(const std::vector<ScoredGroup>& cover) {
  double s = 0.0;
  for (const ScoredGroup& g : cover) s += std::log(g.success);
  return s;
}

bool disjoint(const std::vector<ScoredGroup>& cover) {
  std::set<std::size_t> seen;
  for (const ScoredGroup& g : cover) {
    for (const std::size_t i : g.group) {
      if (!seen.insert(i).second) return false;
    }
  }
  return true;
}

// the oracle: every set of pairwise disjoint groups, the fewest grasps, then the largest
// log-product of successes.
std::pair<std::size_t, double> brute_force(const std::vector<ScoredGroup>& groups, std::size_t objects) {
  std::pair<std::size_t, double> best{objects, 0.0};
  const std::size_t n = groups.size();
  for (std::uint32_t pick = 1; pick < (1u << n); ++pick) {
    std::vector<ScoredGroup> chosen;
    for (std::size_t k = 0; k < n; ++k) {
      if ((pick >> k) & 1u) chosen.push_back(groups[k]);
    }
    if (!disjoint(chosen)) continue;
    const std::size_t g = grasps(chosen, objects);
    const double l = log_success(chosen);
    if (g < best.first || (g == best.first && l > best.second + 1e-12)) best = {g, l};
  }
  return best;
}

TEST(ClearingCover, NoGroupsNoCover) { EXPECT_TRUE(fewest_grasps_cover({}).empty()); }

TEST(ClearingCover, SinglesInTheInputAreIgnored) {
  const std::vector<ScoredGroup> groups{{{3}, 1.0}, {{1, 2}, 0.9}};
  EXPECT_THAT(fewest_grasps_cover(groups), ElementsAre(Field(&ScoredGroup::group, ObjectGroup{1, 2})));
}

TEST(ClearingCover, ARowOfFiveInTwoGraspsNotThree) {
  // a row 0-1-2-3-4 whose triples and pairs of neighbours all have grasps: the middle
  // triple, the tightest, would leave 0 and 4 to single grasps (three in all).
  std::vector<ScoredGroup> groups{{{1, 2, 3}, 0.99}, {{0, 1, 2}, 0.9}, {{2, 3, 4}, 0.8},
                                  {{0, 1}, 0.95},    {{1, 2}, 0.95},    {{2, 3}, 0.95}, {{3, 4}, 0.95}};
  const std::vector<ScoredGroup> cover = fewest_grasps_cover(groups);
  EXPECT_EQ(grasps(cover, 5), 2u);
  // of the two covers with two grasps, {0,1,2}+{3,4} (0.855) beats {0,1}+{2,3,4} (0.76).
  EXPECT_THAT(cover, ElementsAre(Field(&ScoredGroup::group, ObjectGroup{0, 1, 2}),
                                 Field(&ScoredGroup::group, ObjectGroup{3, 4})));
}

TEST(ClearingCover, PrefersTheSurerCoverOfAsManyGrasps) {
  const std::vector<ScoredGroup> groups{{{0, 1}, 0.6}, {{2, 3}, 0.6}, {{1, 2}, 0.99}, {{0, 3}, 0.99}};
  const std::vector<ScoredGroup> cover = fewest_grasps_cover(groups);
  EXPECT_THAT(cover, ElementsAre(Field(&ScoredGroup::group, ObjectGroup{0, 3}),
                                 Field(&ScoredGroup::group, ObjectGroup{1, 2})));
}

TEST(ClearingCover, SeparateComponentsAreCoveredApart) {
  const std::vector<ScoredGroup> groups{{{10, 11, 12}, 0.9}, {{0, 1}, 0.8}, {{11, 12}, 0.9}};
  EXPECT_THAT(fewest_grasps_cover(groups), ElementsAre(Field(&ScoredGroup::group, ObjectGroup{10, 11, 12}),
                                                       Field(&ScoredGroup::group, ObjectGroup{0, 1})));
}

TEST(ClearingCover, MatchesTheBruteForceOracleOnRandomGroups) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t objects = 3 + rng() % 9;
    const std::size_t count = 1 + rng() % 14;
    std::vector<ScoredGroup> groups;
    std::set<ObjectGroup> distinct;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t size = 2 + rng() % 3;
      std::set<std::size_t> members;
      while (members.size() < std::min(size, objects)) members.insert(rng() % objects);
      ObjectGroup g(members.begin(), members.end());
      if (!distinct.insert(g).second) continue;
      groups.push_back({g, 0.05 + 0.95 * static_cast<double>(rng() % 1000) / 1000.0});
    }
    const std::vector<ScoredGroup> cover = fewest_grasps_cover(groups);
    ASSERT_TRUE(disjoint(cover)) << "trial " << trial;
    const auto [best_grasps, best_log] = brute_force(groups, objects);
    ASSERT_EQ(grasps(cover, objects), best_grasps) << "trial " << trial;
    ASSERT_NEAR(log_success(cover), best_log, 1e-9) << "trial " << trial;
    // the answer depends on the groups, not on their order.
    std::vector<ScoredGroup> reversed(groups.rbegin(), groups.rend());
    const std::vector<ScoredGroup> again = fewest_grasps_cover(reversed);
    ASSERT_EQ(again.size(), cover.size());
    for (std::size_t k = 0; k < cover.size(); ++k) ASSERT_EQ(again[k].group, cover[k].group) << "trial " << trial;
  }
}

TEST(ClearingCover, ComesOutLargestFirstThenSurest) {
  const std::vector<ScoredGroup> groups{{{0, 1}, 0.7}, {{4, 5}, 0.9}, {{7, 8, 9}, 0.6}};
  EXPECT_THAT(fewest_grasps_cover(groups), ElementsAre(Field(&ScoredGroup::group, ObjectGroup{7, 8, 9}),
                                                       Field(&ScoredGroup::group, ObjectGroup{4, 5}),
                                                       Field(&ScoredGroup::group, ObjectGroup{0, 1})));
}

TEST(ClearingCover, ALargeComponentIsCoveredGreedilyAndDisjointly) {
  // a chain of kMaxExactCover + 6 objects, every neighbouring pair a group.
  std::vector<ScoredGroup> groups;
  const std::size_t n = kMaxExactCover + 6;
  for (std::size_t i = 0; i + 1 < n; ++i) groups.push_back({{i, i + 1}, 0.9});
  const std::vector<ScoredGroup> cover = fewest_grasps_cover(groups);
  EXPECT_TRUE(disjoint(cover));
  EXPECT_EQ(objects_of(cover).size(), n);  // greedy in member order pairs 0-1, 2-3, ...
}

TEST(ClearingCover, ADenseHeapEndsInADisjointCover) {
  // 22 objects, every pair and every triple of neighbours a group: more sets of covered
  // objects than the exact search visits; the cover is still disjoint and whole.
  std::vector<ScoredGroup> groups;
  const std::size_t n = 22;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) groups.push_back({{i, j}, 0.9});
    if (i + 2 < n) groups.push_back({{i, i + 1, i + 2}, 0.8});
  }
  const std::vector<ScoredGroup> cover = fewest_grasps_cover(groups);
  EXPECT_TRUE(disjoint(cover));
  EXPECT_EQ(objects_of(cover).size(), n);
  EXPECT_LE(grasps(cover, n), 11u);
}

}  // namespace
}  // namespace mog::pick
