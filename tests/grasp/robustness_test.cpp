#include "mog/grasp/robustness.hpp"

#include <gtest/gtest.h>

namespace mog::grasp {
namespace {

model::SceneObject box(const std::string& id, double sx, double sy, geom::Pose2 pose) {
  return {id, {.name = {}, .object_class = {}, .footprint = geom::ConvexPolygon::rectangle(sx, sy), .height_m = 0.03},
          pose};
}

// two 20 mm cubes in a row along x, 1 mm apart.
model::Scene two_cubes() {
  return model::Scene::make({box("a", 0.02, 0.02, {-0.0105, 0.0, 0.0}), box("b", 0.02, 0.02, {0.0105, 0.0, 0.0})});
}

TEST(Robustness, ExactPosesGiveZeroOrOne) {
  const model::Scene s = two_cubes();
  const GraspEvaluator ev(s, {0, 1});
  const RobustnessEstimator exact(ev, {.sigma = {}, .samples = 16, .seed = 1});
  EXPECT_EQ(exact.samples(), 16u);
  EXPECT_EQ(exact.admissible_share({0.0, 0.0, 0.0}), 1.0);   // along the row: admissible
  EXPECT_EQ(exact.admissible_share({0.0, 0.03, 0.0}), 0.0);  // beside the row: no object in S
}

TEST(Robustness, ExpectedSuccessAveragesThePredictionOverAdmissibleCopies) {
  const model::Scene s = two_cubes();
  const GraspEvaluator ev(s, {0, 1});
  SuccessModel::Tree leaf(1);
  leaf[0].value = 0.0f;
  const SuccessModel half("a coin", 0.0, {leaf});  // predicts 0.5 everywhere
  const RobustnessEstimator r(ev, {.sigma = model::kCameraPoseSigma, .samples = 200, .seed = 3});
  for (const Grasp g : {Grasp{0.0, 0.0, 0.0}, Grasp{0.0, 0.0185, 0.0}, Grasp{0.0, 0.03, 0.0}}) {
    EXPECT_DOUBLE_EQ(r.expected_success(g, half), 0.5 * r.admissible_share(g));
  }
}

TEST(Robustness, GrazingGraspsAreLessRobustThanCentredOnes) {
  const model::Scene s = two_cubes();
  const GraspEvaluator ev(s, {0, 1});
  const RobustnessEstimator r(ev, {.sigma = model::kCameraPoseSigma, .samples = 400, .seed = 3});
  // S (20 mm across) centred on the row, and shifted so each cube has only 1.5 mm in S.
  const Grasp centred{0.0, 0.0, 0.0};
  const Grasp grazing{0.0, 0.0185, 0.0};
  ASSERT_EQ(ev.evaluate(centred).reason, Reason::admissible);
  ASSERT_EQ(ev.evaluate(grazing).reason, Reason::admissible);
  EXPECT_GT(r.admissible_share(centred), 0.99);
  // each cube leaves S when its own error across exceeds 1.5 mm (about 7 % each with
  // 1 mm sigma, and its yaw may still keep a corner in): clearly below the centred grasp.
  const double p = r.admissible_share(grazing);
  EXPECT_LT(p, 0.95);
  EXPECT_GT(p, 0.6);
}

TEST(Robustness, SameSeedSameCopies) {
  const model::Scene s = two_cubes();
  const GraspEvaluator ev(s, {0, 1});
  const RobustnessOptions o{.sigma = {0.002, 0.05}, .samples = 50, .seed = 9};
  const RobustnessEstimator a(ev, o);
  const RobustnessEstimator b(ev, o);
  const RobustnessEstimator other(ev, {.sigma = {0.002, 0.05}, .samples = 50, .seed = 10});
  int differs = 0;
  for (double y = 0.0; y < 0.02; y += 0.001) {
    EXPECT_EQ(a.admissible_share({0.0, y, 0.0}), b.admissible_share({0.0, y, 0.0}));
    differs += a.admissible_share({0.0, y, 0.0}) != other.admissible_share({0.0, y, 0.0}) ? 1 : 0;
  }
  EXPECT_GT(differs, 0);
}

TEST(Robustness, CopiesDoNotInterpenetrate) {
  // 1 mm apart with 1 mm noise, the copies would often overlap: then h0 < h_fmin along the
  // row, a failure no real table shows. Separated, the grasp along the row stays admissible.
  const model::Scene s = two_cubes();
  const GraspEvaluator ev(s, {0, 1});
  const RobustnessEstimator r(ev, {.sigma = {0.001, 0.0}, .samples = 200, .seed = 4});
  EXPECT_EQ(r.admissible_share({0.0, 0.0, 0.0}), 1.0);
}

}  // namespace
}  // namespace mog::grasp
