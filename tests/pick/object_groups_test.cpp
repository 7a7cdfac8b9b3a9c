// CreateObjGroups and RankObjGroups on hand-built layouts.

#include "mog/pick/object_groups.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"

namespace mog::pick {
namespace {

using ::testing::ElementsAre;

// 25 mm cubes at the given centres (m), ids c0, c1, ...
model::Scene cubes(std::initializer_list<geom::Vec2> centres) {
  const model::ObjectShape& cube = *io::builtin_library().find("small_yellow_cube");
  std::vector<model::SceneObject> objects;
  for (const geom::Vec2 c : centres) {
    std::string id = "c";
    id += std::to_string(objects.size());
    objects.emplace_back(id, cube, geom::Pose2{c.x, c.y, 0.0});
  }
  return model::Scene::make(std::move(objects));
}

constexpr double kRadius = 0.0375;  // half the 2F-85's 75 mm opening

TEST(ObjectGroups, RadiusIsHalfTheOpening) {
  EXPECT_DOUBLE_EQ(group_radius(model::Gripper{}), kRadius);
  model::Gripper wide;
  wide.opening_m = 0.14;
  EXPECT_DOUBLE_EQ(group_radius(wide), 0.07);
}

TEST(ObjectGroups, OneObjectHasOnlyItsSingleGroup) {
  EXPECT_THAT(create_object_groups(cubes({{0.0, 0.0}}), kRadius), ElementsAre(ObjectGroup{0}));
}

TEST(ObjectGroups, TwoClustersFarApart) {
  // a pair at the origin, a triple 0.3 m away; within each, centres 30 mm apart.
  const model::Scene s = cubes({{0.0, 0.0}, {0.03, 0.0}, {0.3, 0.0}, {0.33, 0.0}, {0.315, 0.026}});
  const std::vector<ObjectGroup> g = create_object_groups(s, kRadius);
  EXPECT_THAT(g, ElementsAre(ObjectGroup{0, 1}, ObjectGroup{2, 3, 4}, ObjectGroup{0}, ObjectGroup{1}, ObjectGroup{2},
                             ObjectGroup{3}, ObjectGroup{4}));
}

TEST(ObjectGroups, AChainKeepsOnlyTheMiddleObjectsGroup) {
  // a - b - c, 30 mm apart: a and c are 60 mm apart, beyond the radius. {a, b} and {b, c}
  // are subsets of b's {a, b, c}.
  const model::Scene s = cubes({{0.0, 0.0}, {0.03, 0.0}, {0.06, 0.0}});
  EXPECT_THAT(create_object_groups(s, kRadius),
              ElementsAre(ObjectGroup{0, 1, 2}, ObjectGroup{0}, ObjectGroup{1}, ObjectGroup{2}));
}

TEST(ObjectGroups, ALongerChainKeepsOverlappingTriples) {
  // a b c d: b gives {a, b, c}, c gives {b, c, d}; neither contains the other.
  const model::Scene s = cubes({{0.0, 0.0}, {0.03, 0.0}, {0.06, 0.0}, {0.09, 0.0}});
  EXPECT_THAT(create_object_groups(s, kRadius), ElementsAre(ObjectGroup{0, 1, 2}, ObjectGroup{1, 2, 3}, ObjectGroup{0},
                                                            ObjectGroup{1}, ObjectGroup{2}, ObjectGroup{3}));
}

TEST(ObjectGroups, SupersetRuleDropsContainedGroupsButNeverSingles) {
  // a star: the centre sees all four, each arm sees only the centre (arms 60+ mm apart).
  const model::Scene s = cubes({{0.0, 0.0}, {0.035, 0.0}, {-0.035, 0.0}, {0.0, 0.035}});
  const std::vector<ObjectGroup> g = create_object_groups(s, kRadius);
  EXPECT_THAT(g, ElementsAre(ObjectGroup{0, 1, 2, 3}, ObjectGroup{0}, ObjectGroup{1}, ObjectGroup{2}, ObjectGroup{3}));
}

TEST(ObjectGroups, DuplicateGroupsAreKeptOnce) {
  // two objects that see each other spawn the same group {a, b}: one copy.
  const model::Scene s = cubes({{0.0, 0.0}, {0.03, 0.0}});
  EXPECT_THAT(create_object_groups(s, kRadius), ElementsAre(ObjectGroup{0, 1}, ObjectGroup{0}, ObjectGroup{1}));
}

TEST(ObjectGroups, TheRadiusIsMeasuredBetweenCentroids) {
  EXPECT_EQ(create_object_groups(cubes({{0.0, 0.0}, {0.0374, 0.0}}), kRadius).size(), 3u);
  EXPECT_EQ(create_object_groups(cubes({{0.0, 0.0}, {0.0376, 0.0}}), kRadius).size(), 2u);
  // the red triangle's frame origin is 6 mm from its centroid: the centroid decides. The
  // cube is 37 mm from the centroid and 43 mm from the origin.
  const model::ObjectShape& tri = *io::builtin_library().find("red_triangle");
  const geom::Vec2 c = tri.footprint.centroid();
  ASSERT_GT(std::hypot(c.x, c.y), 0.005);
  const model::ObjectShape& cube = *io::builtin_library().find("small_yellow_cube");
  const model::Scene s = model::Scene::make(
      {model::SceneObject("t", tri, {0.0, 0.0, 0.0}), model::SceneObject("q", cube, {c.x, c.y + 0.037, 0.0})});
  EXPECT_EQ(create_object_groups(s, kRadius).size(), 3u);
}

TEST(ObjectGroups, RankingIsBySizeThenByMembers) {
  std::vector<ObjectGroup> g{{4}, {1, 2}, {0, 5, 6}, {0}, {0, 3}, {2, 3, 4}, {1}};
  rank_object_groups(g);
  EXPECT_THAT(g, ElementsAre(ObjectGroup{0, 5, 6}, ObjectGroup{2, 3, 4}, ObjectGroup{0, 3}, ObjectGroup{1, 2}, ObjectGroup{0},
                             ObjectGroup{1}, ObjectGroup{4}));
}

TEST(ObjectGroups, RankedGroupsOfATableAreLargestFirstAndCoverEveryObject) {
  const model::Scene s = cubes({{0.0, 0.0}, {0.03, 0.0}, {0.3, 0.0}, {0.33, 0.0}, {0.315, 0.026}, {-0.2, 0.1}});
  std::vector<ObjectGroup> g = create_object_groups(s, kRadius);
  rank_object_groups(g);
  for (std::size_t k = 1; k < g.size(); ++k) EXPECT_GE(g[k - 1].size(), g[k].size());
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_NE(std::find(g.begin(), g.end(), ObjectGroup{i}), g.end()) << i;
  EXPECT_EQ(g.front(), (ObjectGroup{2, 3, 4}));
}

// the sub-groups by brute force: every subset of 2..max_size objects whose centres are
// pairwise within the diameter.
std::vector<ObjectGroup> sub_groups_by_subsets(const model::Scene& s, double diameter, std::size_t max_size) {
  std::vector<ObjectGroup> out;
  const std::size_t n = s.size();
  for (std::uint32_t mask = 1; mask < (1u << n); ++mask) {
    ObjectGroup g;
    for (std::size_t i = 0; i < n; ++i) {
      if ((mask >> i) & 1u) g.push_back(i);
    }
    if (g.size() < 2 || g.size() > max_size) continue;
    bool ok = true;
    for (const std::size_t a : g) {
      for (const std::size_t b : g) {
        ok = ok && geom::norm(s.object(a).footprint().centroid() - s.object(b).footprint().centroid()) <= diameter;
      }
    }
    if (ok) out.push_back(g);
  }
  return out;
}

TEST(SubGroups, AreEveryPairwiseNearSetAsBruteForceFindsThem) {
  // two heaps and a chain: cliques of several sizes, and pairs beyond the radius rule.
  const model::Scene s = cubes({{0.0, 0.0}, {0.03, 0.0}, {0.06, 0.0}, {0.09, 0.01}, {0.045, 0.05}, {0.3, 0.0},
                                {0.33, 0.02}, {0.36, 0.0}, {-0.2, 0.1}, {-0.14, 0.1}});
  for (const std::size_t max_size : {2u, 3u, 6u}) {
    std::vector<ObjectGroup> got = create_sub_groups(s, 2 * kRadius, max_size, 1000);
    std::vector<ObjectGroup> want = sub_groups_by_subsets(s, 2 * kRadius, max_size);
    rank_sub_groups(s, want);
    EXPECT_EQ(got, want) << max_size;
  }
}

TEST(SubGroups, KeepTheRadiusGroupsAndFindPairsTheRadiusRuleMisses) {
  // 60 mm apart: beyond half the opening of either centre, within the opening.
  const model::Scene s = cubes({{0.0, 0.0}, {0.06, 0.0}, {0.3, 0.0}, {0.33, 0.0}, {0.315, 0.026}});
  const std::vector<ObjectGroup> sub = create_sub_groups(s, 2 * kRadius, kMaxSubGroupSize, kMaxSubGroups);
  for (const ObjectGroup& g : create_object_groups(s, kRadius)) {
    if (g.size() > 1) {
      EXPECT_NE(std::find(sub.begin(), sub.end(), g), sub.end());
    }
  }
  EXPECT_NE(std::find(sub.begin(), sub.end(), ObjectGroup{0, 1}), sub.end());
  EXPECT_EQ(sub.front(), (ObjectGroup{2, 3, 4}));
}

TEST(SubGroups, RankLargestThenTightestThenByMembers) {
  const model::Scene s = cubes({{0.0, 0.0}, {0.07, 0.0}, {0.3, 0.0}, {0.33, 0.0}, {0.5, 0.0}, {0.53, 0.0}});
  std::vector<ObjectGroup> g{{4, 5}, {0, 1}, {2, 3}};
  rank_sub_groups(s, g);
  EXPECT_THAT(g, ElementsAre(ObjectGroup{2, 3}, ObjectGroup{4, 5}, ObjectGroup{0, 1}));
}

TEST(SubGroups, AtMostTheLimitAndTheFirstInRankOrder) {
  std::initializer_list<geom::Vec2> heap{{0.0, 0.0}, {0.026, 0.0}, {0.0, 0.026}, {0.026, 0.026}, {0.013, 0.052}, {0.039, 0.052}};
  const model::Scene s = cubes(heap);
  const std::vector<ObjectGroup> all = create_sub_groups(s, 2 * kRadius, 6, 1000);
  EXPECT_EQ(all.size(), 57u);  // 2^6 - 6 - 1
  const std::vector<ObjectGroup> some = create_sub_groups(s, 2 * kRadius, 6, 10);
  EXPECT_EQ(some, std::vector<ObjectGroup>(all.begin(), all.begin() + 10));
}

TEST(Clusters, AreTheConnectedComponents) {
  const model::Scene s = cubes({{0.0, 0.0}, {0.3, 0.0}, {0.07, 0.0}, {0.14, 0.0}, {0.37, 0.0}, {-0.2, 0.1}});
  EXPECT_THAT(clusters(s, 0.075), ElementsAre(ObjectGroup{0, 2, 3}, ObjectGroup{1, 4}, ObjectGroup{5}));
}

}  // namespace
}  // namespace mog::pick
