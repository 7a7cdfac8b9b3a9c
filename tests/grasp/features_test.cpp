#include "mog/grasp/features.hpp"

#include <algorithm>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"

namespace mog::grasp {
namespace {

model::SceneObject box(const std::string& id, double sx, double sy, geom::Pose2 pose) {
  return {id, {.name = {}, .object_class = {}, .footprint = geom::ConvexPolygon::rectangle(sx, sy), .height_m = 0.03},
          pose};
}

std::size_t at(std::string_view name) {
  for (std::size_t i = 0; i < kFeatureCount; ++i) {
    if (kFeatureNames[i] == name) return i;
  }
  ADD_FAILURE() << name;
  return 0;
}

// two 20 x 10 mm boxes in a row along x, 1 mm apart; the second turned by 0.3 rad.
class Features : public ::testing::Test {
 protected:
  Features()
      : scene_(model::Scene::make({box("a", 0.02, 0.01, {-0.0105, 0.0, 0.0}), box("b", 0.01, 0.01, {0.01, 0.0, 0.3})})),
        ev_(scene_, {0, 1}) {}

  CandidateFeatures at_grasp(const Grasp& g) {
    set_ = CandidateSet{};
    set_.group_size = 2;
    set_.h_fmin = ev_.h_fmin();
    set_.area_table.assign(2, 0.0);
    Candidate c;
    c.grasp = g;
    c.conditions = ev_.evaluate(g, set_.area_table);
    return FeatureExtractor(ev_).features(set_, c);
  }

  model::Scene scene_;
  GraspEvaluator ev_;
  CandidateSet set_;
};

TEST_F(Features, CentredGraspAlongTheRow) {
  const CandidateFeatures f = at_grasp({0.0, 0.0, 0.0});
  const ConditionResult r = ev_.evaluate({0.0, 0.0, 0.0});
  EXPECT_EQ(f[at("total_area")], r.total_area);
  EXPECT_DOUBLE_EQ(f[at("h_fmin")], 0.02);  // 10 mm each
  EXPECT_DOUBLE_EQ(f[at("slack")], 0.075 - 0.02);
  EXPECT_DOUBLE_EQ(f[at("diameter_margin")], r.h0 - 0.02);
  EXPECT_DOUBLE_EQ(f[at("margin_over_slack")], (r.h0 - 0.02) / 0.055);
  EXPECT_DOUBLE_EQ(f[at("group_size")], 2.0);
  EXPECT_NEAR(f[at("min_share")], 1.0, 1e-12);  // both wholly inside S (20 mm across)
  EXPECT_NEAR(f[at("centroid_margin")], 0.01, 1e-12);
  EXPECT_NEAR(f[at("along_fraction_min")], 1.0, 1e-12);
  EXPECT_NEAR(f[at("across_extent_min")], 0.5, 1e-12);  // box a is 10 mm across a 20 mm jaw
  EXPECT_DOUBLE_EQ(f[at("b_min")], std::min(r.b_left, r.b_right));
  EXPECT_DOUBLE_EQ(f[at("b_max")], std::max(r.b_left, r.b_right));
  // a is aligned; b must turn 0.3 rad to lie flat on a jaw.
  EXPECT_NEAR(f[at("turn_max")], 0.3, 1e-12);
}

TEST_F(Features, GraspShiftedAcrossTheRow) {
  // S from -3 to 17 mm across: box a (5 mm half height) keeps 8 of its 10 mm.
  const CandidateFeatures f = at_grasp({-0.0105, 0.007, 0.0});
  EXPECT_NEAR(f[at("centroid_margin")], 0.01 - 0.007, 1e-12);
  EXPECT_LE(f[at("min_share")], 0.8 + 1e-12);
  EXPECT_NEAR(f[at("across_extent_min")], 0.4, 1e-12);  // 8 of the jaws' 20 mm
  // a rectangle lies flat on a jaw along either of its axes, so turning the grasp by 90
  // degrees changes nothing.
  EXPECT_NEAR(at_grasp({0.0, 0.0, std::numbers::pi / 2})[at("turn_max")], 0.3, 1e-12);
}

// many candidates at once: the same features as each alone, bit for bit.
TEST_F(Features, ManyAtOnceAreEachAlone) {
  const CandidateSet set = generate_candidates(ev_, {.num_positions = 70, .num_orientations = 9});
  std::vector<const Candidate*> all;
  for (const Candidate& c : set.ranked) all.push_back(&c);
  for (const Candidate& c : set.colliding) all.push_back(&c);
  ASSERT_GT(all.size(), 100u);
  const FeatureExtractor fx(ev_);
  std::vector<CandidateFeatures> many(all.size());
  fx.features(set, all, many);
  for (std::size_t j = 0; j < all.size(); ++j) EXPECT_EQ(many[j], fx.features(set, *all[j])) << j;
}

// the features that look at the objects' parts in S against those parts computed from
// grasp_geometry()'s S in the world frame, bit for bit, with many candidates partly in S.
TEST_F(Features, PartsInSAreThoseOfTheGraspGeometry) {
  const CandidateSet set = generate_candidates(ev_, {.num_positions = 70, .num_orientations = 9});
  const FeatureExtractor fx(ev_);
  const model::Gripper& gr = scene_.gripper();
  int partial = 0;
  for (const Candidate& c : set.ranked) {
    const CandidateFeatures f = fx.features(set, c);
    const GraspGeometry g = grasp_geometry(c.grasp, gr);
    double centroid_margin = 1e9, across = 1e9, along = 1e9;
    for (const std::size_t i : ev_.group()) {
      const geom::ConvexPolygon& fp = scene_.object(i).footprint();
      centroid_margin = std::min(centroid_margin, 0.5 * gr.plate_length_m - std::abs(geom::dot(fp.centroid() - g.center, g.across)));
      geom::ClipBuffer part;
      geom::intersect_convex(fp.vertices(), ring(g.region), part);
      std::vector<double> t, s, whole;
      for (const geom::Vec2& p : part.ring()) {
        t.push_back(geom::dot(p - g.center, g.across));
        s.push_back(geom::dot(p - g.center, g.axis));
      }
      for (const geom::Vec2& p : fp.vertices()) whole.push_back(geom::dot(p - g.center, g.axis));
      const auto extent = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end()); };
      const bool in_s = part.count >= 3;
      partial += in_s && part.count != fp.vertices().size() ? 1 : 0;
      across = std::min(across, in_s ? extent(t) / gr.plate_length_m : 0.0);
      along = std::min(along, in_s ? extent(s) / extent(whole) : 0.0);
    }
    EXPECT_EQ(f[at("centroid_margin")], centroid_margin) << c.index;
    EXPECT_EQ(f[at("across_extent_min")], across) << c.index;
    EXPECT_EQ(f[at("along_fraction_min")], along) << c.index;
  }
  EXPECT_GT(partial, 100);
}

}  // namespace
}  // namespace mog::grasp
