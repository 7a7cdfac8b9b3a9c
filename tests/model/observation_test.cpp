#include "mog/model/observation.hpp"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"

namespace mog::model {
namespace {

using ::testing::HasSubstr;

ObjectShape box(double sx, double sy) {
  return ObjectShape{.name = {}, .object_class = {}, .footprint = geom::ConvexPolygon::rectangle(sx, sy),
                     .height_m = 0.02, .color_name = {}, .color = kDefaultObjectColor, .spacing_width_m = 0.0};
}

ObjectShape triangle() {
  const std::vector<geom::Vec2> v{{-0.015, -0.01}, {0.02, -0.012}, {0.0, 0.018}};
  return ObjectShape{.name = {}, .object_class = {}, .footprint = geom::ConvexPolygon::make_or_throw(v),
                     .height_m = 0.02, .color_name = {}, .color = kDefaultObjectColor, .spacing_width_m = 0.0};
}

// the deepest overlap of any pair (negative: every pair apart).
double deepest(const Scene& s) {
  double worst = -1.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      worst = std::max(worst, geom::minimum_translation(s.object(i).footprint().vertices(),
                                                        s.object(j).footprint().vertices()).depth_m);
    }
  }
  return worst;
}

TEST(Observation, MovesNothingWhenNothingOverlaps) {
  // apart, and exactly touching (20 mm boxes 20 mm apart).
  std::vector<SceneObject> objects{SceneObject("a", box(0.02, 0.02), {0.0, 0.0, 0.0}),
                                   SceneObject("b", box(0.02, 0.02), {0.02, 0.0, 0.0}),
                                   SceneObject("c", triangle(), {0.0, 0.05, 0.4})};
  const ResolvedObservation r = resolve_observation(objects);
  EXPECT_TRUE(r.overlaps.empty());
  EXPECT_TRUE(r.adjustments.empty());
  EXPECT_EQ(r.rounds, 0u);
  EXPECT_EQ(r.max_adjustment_m, 0.0);
  ASSERT_EQ(r.scene.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(r.scene.object(i).pose(), objects[i].pose());
}

TEST(Observation, TwoOverlappingBoxesMoveApartEquallyAlongTheirAxis) {
  const ObservationOptions o;
  const ResolvedObservation r = resolve_observation(
      {SceneObject("a", box(0.02, 0.02), {0.0, 0.0, 0.0}), SceneObject("b", box(0.02, 0.02), {0.019, 0.001, 0.0})});
  ASSERT_EQ(r.overlaps.size(), 1u);
  EXPECT_NEAR(r.overlaps[0].depth_m, 0.001, 1e-12);
  ASSERT_EQ(r.adjustments.size(), 2u);
  const double half = 0.5 * (0.001 + o.clearance_m);
  EXPECT_NEAR(r.scene.object(0).pose().x, -half, 1e-12);
  EXPECT_NEAR(r.scene.object(1).pose().x, 0.019 + half, 1e-12);
  EXPECT_EQ(r.scene.object(0).pose().y, 0.0);  // nothing across the axis
  EXPECT_EQ(r.scene.object(1).pose().y, 0.001);
  EXPECT_NEAR(r.adjustments[1].distance_m, half, 1e-12);
  EXPECT_NEAR(r.max_adjustment_m, half, 1e-12);
  EXPECT_NEAR(deepest(r.scene), -o.clearance_m, 1e-12);
}

// A overlaps B by delta, B touches C: the least-squares answer moves A by 2 delta / 3 and
// B and C by delta / 3 (plus the clearances), not A and B by delta / 2 each and C by
// delta / 2 after them.
TEST(Observation, PushedNeighboursShareTheMoveOptimally) {
  const double delta = 0.0015;
  const ObservationOptions o;
  const ResolvedObservation r = resolve_observation({SceneObject("a", box(0.02, 0.02), {0.0, 0.0, 0.0}),
                                                     SceneObject("b", box(0.02, 0.02), {0.02 - delta, 0.0, 0.0}),
                                                     SceneObject("c", box(0.02, 0.02), {0.04 - delta, 0.0, 0.0})});
  ASSERT_EQ(r.overlaps.size(), 1u);  // c only touched b as observed
  EXPECT_EQ(r.rounds, 2u);           // b's move pushes it into c: a second round
  const double c = o.clearance_m;
  EXPECT_NEAR(r.scene.object(0).pose().x, -2.0 * delta / 3.0 - c, 1e-12);
  EXPECT_NEAR(r.scene.object(1).pose().x, 0.02 - delta + delta / 3.0, 1e-12);
  EXPECT_NEAR(r.scene.object(2).pose().x, 0.04 - delta + delta / 3.0 + c, 1e-12);
  EXPECT_LE(deepest(r.scene), -c + 1e-12);
}

TEST(Observation, SeparatesNoisyRowsAndKeepsEveryYaw) {
  // rows of seven 50 x 7 mm plates 1 mm apart, observed with 2 mm / 2 degree noise.
  Rng rng(5);
  const ObservationOptions o{.overlap_tolerance_m = 0.02};
  std::size_t resolved_rows = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<SceneObject> truth;
    for (std::size_t k = 0; k < 7; ++k) {
      std::string id(1, static_cast<char>('a' + k));
      truth.emplace_back(std::move(id), box(0.05, 0.007), geom::Pose2{0.0, 0.008 * static_cast<double>(k), 0.0});
    }
    const PoseSigma sigma{0.002, 2.0 * std::numbers::pi / 180.0};
    const std::vector<SceneObject> seen = perturb_objects(truth, sigma, rng);
    const ResolvedObservation r = resolve_observation(seen, {}, o);
    resolved_rows += r.overlaps.empty() ? 0u : 1u;
    EXPECT_LE(deepest(r.scene), o.touch_tolerance_m) << trial;
    std::vector<bool> moved(seen.size(), false);
    for (const PoseAdjustment& a : r.adjustments) {
      moved[a.index] = true;
      EXPECT_EQ(a.observed, seen[a.index].pose());
      EXPECT_EQ(a.resolved, r.scene.object(a.index).pose());
      EXPECT_NEAR(a.distance_m, std::hypot(a.resolved.x - a.observed.x, a.resolved.y - a.observed.y), 1e-15);
    }
    for (std::size_t i = 0; i < seen.size(); ++i) {
      EXPECT_EQ(r.scene.object(i).pose().theta, seen[i].pose().theta);
      if (!moved[i]) {
        EXPECT_EQ(r.scene.object(i).pose(), seen[i].pose());
      }
    }
    // every object that overlapped something as observed was moved.
    for (const ObservedOverlap& p : r.overlaps) EXPECT_TRUE(moved[p.first] && moved[p.second]);
  }
  EXPECT_GT(resolved_rows, 100u);
}

TEST(Observation, BeyondTheToleranceIsRejectedWithTheOverlapMessage) {
  const ObservationOptions o{.overlap_tolerance_m = 0.002};
  try {
    (void)resolve_observation(
        {SceneObject("a", box(0.02, 0.02), {}), SceneObject("b", box(0.02, 0.02), {0.017, 0.0, 0.0})}, {}, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "objects[1]");
    EXPECT_THAT(e.what(), HasSubstr("object \"b\" overlaps object \"a\" (objects[0]) by 0.003 m"));
    EXPECT_THAT(e.what(), HasSubstr("more than the overlap tolerance of 0.002 m"));
  }
  // within it: separated.
  EXPECT_EQ(resolve_observation({SceneObject("a", box(0.02, 0.02), {}),
                                 SceneObject("b", box(0.02, 0.02), {0.0185, 0.0, 0.0})}, {}, o)
                .adjustments.size(),
            2u);
}

TEST(Observation, ValidatesLikeSceneMake) {
  try {
    (void)resolve_observation({SceneObject("a", box(0.02, 0.02), {}), SceneObject("a", box(0.02, 0.02), {0.019, 0, 0})});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "objects[1].id");
  }
  EXPECT_THROW((void)resolve_observation({SceneObject("a", box(0.02, 0.02), {})}, {},
                                         ObservationOptions{.overlap_tolerance_m = -1.0}),
               std::invalid_argument);
}

TEST(Observation, GivesUpAfterMaxRounds) {
  // the chain above needs two rounds.
  const ObservationOptions o{.max_rounds = 1};
  try {
    (void)resolve_observation({SceneObject("a", box(0.02, 0.02), {0.0, 0.0, 0.0}),
                               SceneObject("b", box(0.02, 0.02), {0.0185, 0.0, 0.0}),
                               SceneObject("c", box(0.02, 0.02), {0.0385, 0.0, 0.0})},
                              {}, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot be separated within 1 rounds"));
  }
}

TEST(Observation, ToleranceFollowsTheSigma) {
  EXPECT_EQ(overlap_tolerance_for({}), kOverlapTolerance);
  const double t1 = overlap_tolerance_for(kCameraPoseSigma);
  EXPECT_NEAR(t1, 3.0 * std::sqrt(2e-6 + 2.0 * std::pow(0.025 * std::numbers::pi / 180.0, 2)), 1e-15);
  EXPECT_NEAR(overlap_tolerance_for({0.002, 2.0 * std::numbers::pi / 180.0}), 2.0 * t1, 1e-15);
  EXPECT_EQ(ObservationOptions{}.overlap_tolerance_m, t1);
  // a pair of two sigmas: for equal ones the tolerance of either.
  EXPECT_NEAR(overlap_tolerance_for(kCameraPoseSigma, kCameraPoseSigma), t1, 1e-15);
  EXPECT_EQ(overlap_tolerance_for(PoseSigma{}, PoseSigma{}), kOverlapTolerance);
  EXPECT_NEAR(overlap_tolerance_for(PoseSigma{0.003, 0.0}, PoseSigma{0.004, 0.0}), 3.0 * 0.005, 1e-15);
}

SceneObject observed(const std::string& id, double x, std::optional<PoseSigma> sigma) {
  SceneObject o(id, box(0.02, 0.02), {x, 0.0, 0.0});
  o.set_observation(sigma, std::nullopt);
  return o;
}

// a pair whose objects carry their own sigmas may overlap by what those explain, more or
// less than the scene-wide tolerance; an explicit tolerance holds for every pair.
TEST(Observation, ObjectsOwnSigmasSetTheirPairsTolerance) {
  const PoseSigma unsure{0.004, 0.0};  // pair tolerance 3 sqrt(2) 4 mm = 17 mm
  const std::vector<SceneObject> deep{observed("a", 0.0, unsure), observed("b", 0.01, unsure)};  // 10 mm deep
  EXPECT_EQ(resolve_observation(deep).adjustments.size(), 2u);
  ObservationOptions given;
  given.object_sigmas = false;
  EXPECT_THROW((void)resolve_observation(deep, {}, given), InputError);
  // sure of both: 3 mm of overlap is more than 3 sqrt(2) 0.2 mm explains.
  const PoseSigma sure{0.0002, 0.0};
  try {
    (void)resolve_observation({observed("a", 0.0, sure), observed("b", 0.017, sure)});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("more than the overlap tolerance of 0.00084"));
  }
  // one object without a sigma counts as the scene-wide one (by default 1 mm / 1 degree).
  ObservationOptions wide;
  wide.pose_sigma = PoseSigma{0.004, 0.0};
  EXPECT_EQ(resolve_observation({observed("a", 0.0, unsure), observed("b", 0.01, std::nullopt)}, {}, wide).adjustments.size(), 2u);
  EXPECT_THROW((void)resolve_observation({observed("a", 0.0, sure), observed("b", 0.01, std::nullopt)}), InputError);
}

// copies of a scene whose objects carry their own sigmas: each moves by its own.
TEST(Observation, PerturbedCopiesMoveEachObjectByItsOwnSigma) {
  const Scene s = Scene::make({observed("still", 0.0, PoseSigma{}), observed("plain", 0.1, std::nullopt),
                               observed("shaky", 0.2, PoseSigma{0.003, 0.05})});
  const std::vector<Scene> copies = perturbed_scenes(s, kCameraPoseSigma, 20, 4);
  double plain = 0.0, shaky = 0.0;
  for (const Scene& c : copies) {
    EXPECT_EQ(c.object(0).pose(), s.object(0).pose());
    plain += std::pow(c.object(1).pose().x - 0.1, 2);
    shaky += std::pow(c.object(2).pose().x - 0.2, 2);
  }
  EXPECT_GT(plain, 0.0);
  EXPECT_GT(shaky, 4.0 * plain);  // 3 mm against 1 mm
  // objects without a sigma of their own: the copies of before, draw for draw.
  const Scene bare = Scene::make({SceneObject("still", box(0.02, 0.02), {0.0, 0.0, 0.0}),
                                  SceneObject("plain", box(0.02, 0.02), {0.1, 0.0, 0.0}),
                                  SceneObject("shaky", box(0.02, 0.02), {0.2, 0.0, 0.0})});
  const std::vector<Scene> bare_copies = perturbed_scenes(bare, kCameraPoseSigma, 20, 4);
  for (std::size_t k = 0; k < copies.size(); ++k) EXPECT_EQ(copies[k].object(1).pose(), bare_copies[k].object(1).pose());
}

}  // namespace
}  // namespace mog::model
