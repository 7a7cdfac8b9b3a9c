#include "mog/grasp/landing_risk.hpp"

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"
#include "mog/grasp/candidates.hpp"
#include "mog/grasp/conditions.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"

namespace mog::grasp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

model::SceneObject box(const std::string& id, double sx, double sy, geom::Pose2 pose) {
  return {id, {.name = {}, .object_class = {}, .footprint = geom::ConvexPolygon::rectangle(sx, sy), .height_m = 0.03},
          pose};
}

// a grasp along x whose right jaw's outer face lies `gap` beyond the +x side of a 20 mm
// cube at the origin; the left jaw and S lie farther along +x, free.
Grasp right_jaw_beside_cube(const model::Gripper& gr, double gap) {
  // the right jaw spans [-ho - thickness, -ho] from the grasp's centre along the axis.
  const double ho = 0.5 * gr.opening_m;
  return {0.01 + gap + ho + gr.plate_thickness_m, 0.0, 0.0};
}

TEST(LandingRisk, AJawOneMillimetreFromAnObjectIsRiskyWithSigmaAndSafeWithout) {
  const model::Scene s = model::Scene::make({box("a", 0.02, 0.02, {0.0, 0.0, 0.0})});
  const Grasp g = right_jaw_beside_cube(s.gripper(), 0.001);
  ASSERT_FALSE(GraspEvaluator(s, {0}).evaluate(g).collision);
  const LandingRisk exact(s, model::PoseSigma{});
  EXPECT_EQ(exact.risk(g), 0.0);
  const LandingRisk none(s, std::nullopt);
  EXPECT_EQ(none.risk(g), 0.0);
  const LandingRisk told(s, model::kCameraPoseSigma);
  // the cube's side moves beyond 1 mm towards the jaw with probability 1 - Phi(1) =
  // 0.159 by translation alone; its rotation adds its corners.
  EXPECT_GT(told.risk(g), 0.159);
  EXPECT_LT(told.risk(g), 0.3);
  EXPECT_EQ(told.probability(g, 0, Jaw::left), 0.0);
  EXPECT_NEAR(told.probability(g, 0, Jaw::right), told.risk(g), 1e-15);
  // closer is riskier, farther safer.
  EXPECT_GT(told.risk(right_jaw_beside_cube(s.gripper(), 0.0002)), told.risk(g));
  EXPECT_LT(told.risk(right_jaw_beside_cube(s.gripper(), 0.003)), 0.01);
}

TEST(LandingRisk, AFarObjectHasNone) {
  const model::Scene s = model::Scene::make({box("a", 0.02, 0.02, {0.0, 0.0, 0.0}), box("far", 0.02, 0.02, {0.3, 0.2, 0.4})});
  const LandingRisk r(s, model::PoseSigma{0.002, 2.0 * kDeg});
  const Grasp g = right_jaw_beside_cube(s.gripper(), 0.001);
  EXPECT_EQ(r.probability(g, 1, Jaw::left), 0.0);
  EXPECT_EQ(r.probability(g, 1, Jaw::right), 0.0);
  const std::vector<ObjectLanding> by = r.by_object(g);
  ASSERT_EQ(by.size(), 1u);
  EXPECT_EQ(by[0].object, 0u);
  // 25 mm of free table around the jaws: nothing at 2 mm / 2 degrees.
  EXPECT_EQ(r.risk(right_jaw_beside_cube(s.gripper(), 0.025)), 0.0);
}

// turning a grasp by pi swaps its jaws and nothing else.
TEST(LandingRisk, IsSymmetricInTheJaws) {
  const model::Scene s = model::Scene::make(std::vector<model::SceneObject>{
      box("a", 0.02, 0.03, {0.0, 0.0, 0.1}), box("b", 0.015, 0.04, {0.08, 0.01, -0.3})});
  const LandingRisk r(s, model::PoseSigma{0.0015, 1.5 * kDeg});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.13);
  std::uniform_real_distribution<double> a(0.0, std::numbers::pi);
  int risky = 0;
  for (int k = 0; k < 300; ++k) {
    const Grasp g{u(rng), 0.3 * u(rng), a(rng)};
    const Grasp turned{g.x, g.y, g.theta + std::numbers::pi};
    EXPECT_NEAR(r.risk(g), r.risk(turned), 1e-12);
    for (std::size_t i = 0; i < s.size(); ++i) {
      EXPECT_NEAR(r.probability(g, i, Jaw::left), r.probability(turned, i, Jaw::right), 1e-12);
      EXPECT_NEAR(r.probability(g, i, Jaw::right), r.probability(turned, i, Jaw::left), 1e-12);
    }
    risky += r.risk(g) > 0.01 && r.risk(g) < 0.99 ? 1 : 0;
  }
  EXPECT_GT(risky, 20);  // the grasps do test partial risks
}

TEST(LandingRisk, AnObjectsOwnSigmaOverridesTheSceneWideOne) {
  model::SceneObject sure = box("sure", 0.02, 0.02, {0.0, 0.0, 0.0});
  sure.set_observation(model::PoseSigma{}, 0.9);
  model::SceneObject unsure = box("unsure", 0.02, 0.02, {0.0, 0.0, 0.0});
  unsure.set_observation(model::PoseSigma{0.002, 2.0 * kDeg}, std::nullopt);
  const model::SceneObject plain = box("plain", 0.02, 0.02, {0.0, 0.0, 0.0});
  const model::Scene s_sure = model::Scene::make({sure});
  const model::Scene s_unsure = model::Scene::make({unsure});
  const model::Scene s_plain = model::Scene::make({plain});
  const Grasp g = right_jaw_beside_cube(s_plain.gripper(), 0.001);

  EXPECT_EQ(object_pose_sigma(sure, model::kCameraPoseSigma), model::PoseSigma{});
  EXPECT_EQ(object_pose_sigma(plain, model::kCameraPoseSigma), model::kCameraPoseSigma);
  EXPECT_EQ(object_pose_sigma(plain, std::nullopt), model::PoseSigma{});
  EXPECT_FALSE(has_pose_uncertainty(s_sure, model::kCameraPoseSigma));
  EXPECT_TRUE(has_pose_uncertainty(s_unsure, std::nullopt));
  EXPECT_FALSE(has_pose_uncertainty(s_plain, std::nullopt));

  // exact by its own sigma although the scene-wide one is 1 mm / 1 degree.
  EXPECT_EQ(LandingRisk(s_sure, model::kCameraPoseSigma).risk(g), 0.0);
  // its own 2 mm / 2 degrees, whatever the scene-wide one says.
  const double own = LandingRisk(s_unsure, std::nullopt).risk(g);
  EXPECT_EQ(LandingRisk(s_unsure, model::kCameraPoseSigma).risk(g), own);
  EXPECT_EQ(LandingRisk(s_plain, model::PoseSigma{0.002, 2.0 * kDeg}).risk(g), own);
  EXPECT_GT(own, LandingRisk(s_plain, model::kCameraPoseSigma).risk(g));
}

TEST(LandingRisk, ExactPosesGiveOneInCollisionAndZeroOtherwise) {
  const model::Scene s = io::parse_scene(io::default_table_text(), "<table>", io::builtin_library());
  std::vector<std::size_t> group{0, 1, 2};
  const GraspEvaluator ev(s, group);
  const LandingRisk exact(s, std::nullopt);
  const CandidateSet set = generate_candidates(ev);
  ASSERT_FALSE(set.colliding.empty());
  for (const Candidate& c : set.ranked) EXPECT_EQ(exact.risk(c.grasp), 0.0);
  for (const Candidate& c : set.colliding) EXPECT_EQ(exact.risk(c.grasp), 1.0);
}

// The oracle: a brute-force Monte Carlo of the true tables behind the observation. Each
// object's pose is drawn (x, y and the rotation about its centroid), and a grasp lands
// when a jaw of the open gripper overlaps a drawn footprint by more than the collision
// tolerance (geom::overlaps, as the picking cell decides). Grasps are candidates of the
// default table's groups whose risk is not negligible; the risk must lie within 4.5
// standard errors of the Monte Carlo share, plus 0.003 for the rotation's quadrature.
TEST(LandingRisk, AgreesWithABruteForceMonteCarlo) {
  const model::Scene s = io::parse_scene(io::default_table_text(), "<table>", io::builtin_library());
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01(0.0, 1.0);
  int compared = 0;
  double worst = 0.0;  // largest deviation over its bound
  for (const model::PoseSigma sigma : {model::PoseSigma{0.001, 1.0 * kDeg}, model::PoseSigma{0.002, 2.0 * kDeg},
                                        model::PoseSigma{0.0005, 3.0 * kDeg}}) {
    const LandingRisk r(s, sigma);
    std::vector<Grasp> grasps;
    for (std::size_t first = 0; first + 1 < s.size() && grasps.size() < 24; first += 3) {
      const GraspEvaluator ev(s, {first, first + 1});
      const CandidateSet set = generate_candidates(ev);
      for (std::size_t k = 0; k < set.ranked.size(); k += 3) {
        const double p = r.risk(set.ranked[k].grasp);
        if (p > 0.02 && p < 0.98) grasps.push_back(set.ranked[k].grasp);
        if (grasps.size() >= 24) break;
      }
    }
    ASSERT_GE(grasps.size(), 12u);
    constexpr int kDraws = 20000;
    for (const Grasp& g : grasps) {
      const GraspGeometry jaws = grasp_geometry(g, s.gripper());
      int landed = 0;
      for (int k = 0; k < kDraws; ++k) {
        bool any = false;
        for (const model::SceneObject& o : s.objects()) {
          // every object's draw, also when an earlier one already landed: one table per draw.
          const double dx = sigma.xy_m * n01(rng), dy = sigma.xy_m * n01(rng), dt = sigma.theta_rad * n01(rng);
          if (any) continue;
          const geom::Vec2 c = o.footprint().centroid();
          if (geom::norm(c - jaws.center) > 0.1) continue;  // out of reach of both jaws
          std::vector<geom::Vec2> v;
          for (const geom::Vec2& p : o.footprint().vertices()) {
            const geom::Vec2 d = p - c;
            v.push_back({c.x + dx + std::cos(dt) * d.x - std::sin(dt) * d.y, c.y + dy + std::sin(dt) * d.x + std::cos(dt) * d.y});
          }
          any = geom::overlaps(jaws.left_jaw, v, kCollisionTolerance) || geom::overlaps(jaws.right_jaw, v, kCollisionTolerance);
        }
        landed += any ? 1 : 0;
      }
      const double share = static_cast<double>(landed) / kDraws;
      const double p = r.risk(g);
      const double se = std::sqrt(p * (1.0 - p) / kDraws);
      worst = std::max(worst, std::abs(p - share) / (4.5 * se + 0.003));
      EXPECT_NEAR(p, share, 4.5 * se + 0.003) << "grasp " << g.x << ", " << g.y << ", " << g.theta << " sigma "
                                              << sigma.xy_m << ", " << sigma.theta_rad;
      ++compared;
    }
  }
  EXPECT_GE(compared, 36);
  std::cout << "largest deviation from the Monte Carlo share: " << worst << " of its bound\n";
}

}  // namespace
}  // namespace mog::grasp
