#include "mog/grasp/candidates.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"

namespace mog::grasp {
namespace {

model::Scene default_scene() { return io::parse_scene(io::default_scene_text(), "default", io::builtin_library()); }

std::vector<std::size_t> all(const model::Scene& s) {
  std::vector<std::size_t> g(s.size());
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = i;
  return g;
}

TEST(Candidates, GridFollowsThePapersProtocol) {
  const model::Scene s = default_scene();
  const GraspEvaluator ev(s, all(s));
  const std::vector<geom::Vec2> pts = position_samples(ev, {});
  EXPECT_LE(pts.size(), 70u);
  EXPECT_GT(pts.size(), 30u);
  std::vector<geom::Vec2> verts;
  for (const auto& o : s.objects()) verts.insert(verts.end(), o.footprint().vertices().begin(), o.footprint().vertices().end());
  const auto hull = geom::convex_hull(verts);
  for (const auto& p : pts) EXPECT_TRUE(geom::contains(hull, p));
  // the 7 x 10 grid: 7 distinct x (the scene is taller than wide) and 10 distinct y.
  std::set<double> xs, ys;
  for (const auto& p : pts) {
    xs.insert(p.x);
    ys.insert(p.y);
  }
  EXPECT_LE(xs.size(), 7u);
  EXPECT_LE(ys.size(), 10u);
  EXPECT_GE(ys.size(), 9u);
}

TEST(Candidates, OrientationsAndCounts) {
  const model::Scene s = default_scene();
  const GraspEvaluator ev(s, all(s));
  const CandidateSet set = generate_candidates(ev, {});
  EXPECT_EQ(set.generated(), set.positions * 7);
  EXPECT_GT(set.ranked.size(), 100u);
  std::set<double> thetas;
  for (const auto& c : set.ranked) thetas.insert(c.grasp.theta);
  EXPECT_EQ(thetas.size(), 7u);
  EXPECT_EQ(*thetas.begin(), 0.0);
  EXPECT_NEAR(*thetas.rbegin(), 6 * std::numbers::pi / 7, 1e-15);
  for (const auto& c : set.ranked) EXPECT_FALSE(c.conditions.collision);
  for (const auto& c : set.colliding) EXPECT_EQ(c.conditions.reason, Reason::collision);
}

// multi+push's orientations: the N_theta even ones, then each object's narrowest
// direction and the group's line, each once.
TEST(Candidates, ObjectOrientationsAddEachObjectsNarrowestDirectionAndTheGroupsLine) {
  const model::Scene s = default_scene();
  const std::vector<std::size_t> g{0, 1, 2};
  const GraspEvaluator ev(s, g);
  CandidateOptions o;
  EXPECT_EQ(candidate_orientations(ev, o).size(), 7u);
  o.object_orientations = true;
  const std::vector<double> thetas = candidate_orientations(ev, o);
  ASSERT_GE(thetas.size(), 8u);
  ASSERT_LE(thetas.size(), 7u + g.size() + 1u);
  for (std::size_t k = 0; k < 7; ++k) EXPECT_DOUBLE_EQ(thetas[k], std::numbers::pi * static_cast<double>(k) / 7.0);
  const auto listed = [&](double theta) {
    return std::any_of(thetas.begin(), thetas.end(), [&](double t) {
      const double d = std::fmod(std::abs(t - theta), std::numbers::pi);
      return std::min(d, std::numbers::pi - d) < kSameOrientationRad;
    });
  };
  for (const std::size_t i : g) EXPECT_TRUE(listed(geom::narrowest_direction(s.object(i).footprint().vertices())));
  double longest = 0.0;
  double line = 0.0;
  for (const std::size_t i : g) {
    for (const std::size_t j : g) {
      const geom::Vec2 d = s.object(j).footprint().centroid() - s.object(i).footprint().centroid();
      if (geom::norm(d) > longest) {
        longest = geom::norm(d);
        line = std::atan2(d.y, d.x);
      }
    }
  }
  EXPECT_TRUE(listed(line));
  for (std::size_t a = 0; a < thetas.size(); ++a) {
    EXPECT_GE(thetas[a], 0.0);
    EXPECT_LT(thetas[a], std::numbers::pi);
    for (std::size_t b = a + 1; b < thetas.size(); ++b) {
      const double d = std::fmod(std::abs(thetas[a] - thetas[b]), std::numbers::pi);
      EXPECT_GE(std::min(d, std::numbers::pi - d), kSameOrientationRad);
    }
  }
  // the candidates: every position at every orientation.
  const CandidateSet set = generate_candidates(ev, o);
  EXPECT_EQ(set.generated(), set.positions * thetas.size());
}

// six 50 x 7 mm plates stacked 12 mm apart along y: the paper's 7 directions all lie at
// least 12.9 degrees off their faces' normal (y); with the objects' own orientations the
// candidates also close along y exactly, and some of those are admissible. (The
// conditions admit the askew ones too, clipped to S; in simulation only the face-on
// squeeze lifts such a stack whole: tests/pick/push_planner_test.cpp, MultiPush.)
TEST(Candidates, ObjectOrientationsCloseAStackFaceOn) {
  const model::ObjectShape& plate = *io::builtin_library().find("r_1");
  std::vector<model::SceneObject> objects;
  for (int k = 0; k < 6; ++k) {
    objects.emplace_back(std::string(1, static_cast<char>('a' + k)), plate, geom::Pose2{0.0, 0.012 * k, 0.0});
  }
  const model::Scene s = model::Scene::make(std::move(objects));
  const GraspEvaluator ev(s, all(s));
  const auto face_on = [](const CandidateSet& set) {
    std::size_t n = 0;
    for (const Candidate& c : set.ranked) {
      n += c.conditions.reason == Reason::admissible && std::abs(c.grasp.theta - std::numbers::pi / 2) < 1e-12;
    }
    return n;
  };
  EXPECT_EQ(face_on(generate_candidates(ev, {})), 0u);
  CandidateOptions o;
  o.object_orientations = true;
  // every plate has the same narrowest direction and the stack's line is along it: one
  // direction added.
  EXPECT_EQ(candidate_orientations(ev, o).size(), 8u);
  EXPECT_GT(face_on(generate_candidates(ev, o)), 0u);
}

TEST(Candidates, RankingIsAPermutationSortedByTotalArea) {
  const model::Scene s = default_scene();
  const GraspEvaluator ev(s, all(s));
  const CandidateSet set = generate_candidates(ev, {});
  std::set<std::uint32_t> seen;
  for (const auto& c : set.ranked) EXPECT_TRUE(seen.insert(c.index).second);
  for (const auto& c : set.colliding) EXPECT_TRUE(seen.insert(c.index).second);
  EXPECT_EQ(seen.size(), set.generated());
  EXPECT_EQ(*seen.rbegin(), set.generated() - 1);
  for (std::size_t i = 1; i < set.ranked.size(); ++i) {
    const auto& a = set.ranked[i - 1];
    const auto& b = set.ranked[i];
    EXPECT_TRUE(a.conditions.total_area > b.conditions.total_area ||
                (a.conditions.total_area == b.conditions.total_area && a.index < b.index));
  }
  // the stored areas are each candidate's and add up to its total.
  for (const auto& c : set.ranked) {
    double sum = 0;
    for (const double a : set.areas(c)) sum += a;
    EXPECT_NEAR(sum, c.conditions.total_area, 1e-15);
    std::vector<double> again(set.group_size);
    (void)ev.evaluate(c.grasp, again);
    EXPECT_TRUE(std::equal(again.begin(), again.end(), set.areas(c).begin()));
  }
}

TEST(Candidates, TiesBreakByGenerationOrder) {
  std::vector<Candidate> cs(4);
  for (std::uint32_t i = 0; i < 4; ++i) cs[i].index = 3 - i;
  cs[0].conditions.total_area = 1.0;
  cs[1].conditions.total_area = 2.0;
  cs[2].conditions.total_area = 1.0;
  cs[3].conditions.total_area = 2.0;
  rank_by_total_area(cs);
  EXPECT_EQ(cs[0].index, 0u);
  EXPECT_EQ(cs[1].index, 2u);
  EXPECT_EQ(cs[2].index, 1u);
  EXPECT_EQ(cs[3].index, 3u);
}

TEST(Candidates, SameSeedSameListAndRandomSchemeDependsOnIt) {
  const model::Scene s = default_scene();
  const GraspEvaluator ev(s, all(s));
  CandidateOptions o;
  o.scheme = PositionScheme::random;
  o.seed = 5;
  const CandidateSet a = generate_candidates(ev, o);
  const CandidateSet b = generate_candidates(ev, o);
  ASSERT_EQ(a.ranked.size(), b.ranked.size());
  for (std::size_t i = 0; i < a.ranked.size(); ++i) {
    EXPECT_EQ(a.ranked[i].grasp, b.ranked[i].grasp);
    EXPECT_EQ(a.ranked[i].index, b.ranked[i].index);
  }
  EXPECT_EQ(a.positions, 70u);
  o.seed = 6;
  const CandidateSet c = generate_candidates(ev, o);
  EXPECT_NE(c.ranked.front().grasp, a.ranked.front().grasp);
}

TEST(Candidates, ConfigurableCounts) {
  const model::Scene s = default_scene();
  const GraspEvaluator ev(s, all(s));
  CandidateOptions o;
  o.num_positions = 200;
  o.num_orientations = 12;
  const CandidateSet set = generate_candidates(ev, o);
  EXPECT_GT(set.positions, 70u);
  EXPECT_LE(set.positions, 200u);
  EXPECT_EQ(set.generated(), set.positions * 12);
  o.num_positions = 1;
  EXPECT_LE(position_samples(ev, o).size(), 1u);
}

TEST(Candidates, SubGroupCoversOnlyItsHull) {
  const model::Scene s = default_scene();
  const GraspEvaluator ev(s, {*s.find("pentagon")});
  const auto pts = position_samples(ev, {});
  ASSERT_FALSE(pts.empty());
  for (const auto& p : pts) EXPECT_TRUE(geom::contains(s.object(0).footprint().vertices(), p));
  const CandidateSet set = generate_candidates(ev, {});
  EXPECT_NEAR(set.h_fmin, 0.03539336, 1e-8);
}

}  // namespace
}  // namespace mog::grasp
