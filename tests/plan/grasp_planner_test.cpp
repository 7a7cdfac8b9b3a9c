#include "mog/plan/grasp_planner.hpp"

#include <algorithm>
#include <functional>
#include <mutex>
#include <set>

#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/physics/mujoco_simulator.hpp"

namespace mog::plan {
namespace {

// a simulator whose verdicts are a function of the grasp, recording what it simulated.
class FakeSimulator final : public physics::GraspSimulator {
 public:
  explicit FakeSimulator(std::function<physics::Verdict(const grasp::Grasp&)> verdict) : verdict_(std::move(verdict)) {}
  physics::SimulationResult simulate(const grasp::Grasp& g, std::span<const std::size_t>, bool) const override {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      calls_.push_back(g);
    }
    physics::SimulationResult r;
    r.verdict = verdict_(g);
    return r;
  }
  physics::SimulationResult rest(double) const override { return {}; }
  const physics::PhysicsOptions& options() const override { return options_; }
  std::vector<grasp::Grasp> calls() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return calls_;
  }

 private:
  std::function<physics::Verdict(const grasp::Grasp&)> verdict_;
  physics::PhysicsOptions options_;
  mutable std::mutex mutex_;
  mutable std::vector<grasp::Grasp> calls_;
};

std::function<physics::Verdict(const grasp::Grasp&)> sim_verdicts_of(const grasp::Grasp& success) {
  return [success](const grasp::Grasp& g) { return g == success ? physics::Verdict::success : physics::Verdict::failure; };
}

class Planner : public ::testing::Test {
 protected:
  Planner()
      : scene_(io::parse_scene(io::default_scene_text(), "default", io::builtin_library())),
        ev_(scene_, {0, 1, 2}),
        set_(grasp::generate_candidates(ev_)) {}

  std::vector<grasp::Grasp> admissible_in_rank_order() const {
    std::vector<grasp::Grasp> out;
    for (const auto& c : set_.ranked) {
      if (c.conditions.reason == grasp::Reason::admissible) out.push_back(c.grasp);
    }
    return out;
  }

  model::Scene scene_;
  grasp::GraspEvaluator ev_;
  grasp::CandidateSet set_;
};

TEST_F(Planner, GpSimulatesAdmissibleCandidatesInRankOrderAndReturnsTheFirstSuccess) {
  const std::vector<grasp::Grasp> adm = admissible_in_rank_order();
  ASSERT_GT(adm.size(), 5u);
  const grasp::Grasp target = adm[3];
  FakeSimulator sim([&](const grasp::Grasp& g) { return g == target ? physics::Verdict::success : physics::Verdict::failure; });
  const PlanResult r = plan_with(ev_, set_, sim, {});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(*r.grasp, target);
  EXPECT_EQ(r.simulated, 4u);
  EXPECT_EQ(sim.calls(), std::vector<grasp::Grasp>(adm.begin(), adm.begin() + 4));
  // every candidate ranked above the answer was either simulated or filtered.
  EXPECT_EQ(r.filtered + r.simulated, *r.rank + 1);
  EXPECT_EQ(r.generated, set_.generated());
  EXPECT_EQ(r.collision_free, set_.ranked.size());
}

TEST_F(Planner, InconclusiveIsNotASuccess) {
  const std::vector<grasp::Grasp> adm = admissible_in_rank_order();
  FakeSimulator sim([&](const grasp::Grasp& g) {
    if (g == adm[0]) return physics::Verdict::inconclusive;
    return g == adm[1] ? physics::Verdict::success : physics::Verdict::failure;
  });
  const PlanResult r = plan_with(ev_, set_, sim, {});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(*r.grasp, adm[1]);
  EXPECT_EQ(r.inconclusive, 1u);
}

TEST_F(Planner, NoSuccessMeansNotFoundAfterEveryAdmissibleCandidate) {
  FakeSimulator sim([](const grasp::Grasp&) { return physics::Verdict::failure; });
  const PlanResult r = plan_with(ev_, set_, sim, {});
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.grasp.has_value());
  EXPECT_EQ(r.simulated, admissible_in_rank_order().size());
  EXPECT_EQ(r.simulated + r.filtered, set_.ranked.size());
}

TEST_F(Planner, RankPhysSimulatesEveryCandidateInRankOrder) {
  FakeSimulator sim([](const grasp::Grasp&) { return physics::Verdict::failure; });
  PlannerOptions o;
  o.method = Method::rank_phys;
  const PlanResult r = plan_with(ev_, set_, sim, o);
  EXPECT_EQ(r.filtered, 0u);
  const auto calls = sim.calls();
  ASSERT_EQ(calls.size(), set_.ranked.size());
  for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i], set_.ranked[i].grasp);
}

TEST_F(Planner, RandomOrdersArePermutationsFixedBySeed) {
  const auto order = [&](Method m, std::uint64_t seed) {
    FakeSimulator sim([](const grasp::Grasp&) { return physics::Verdict::failure; });
    PlannerOptions o;
    o.method = m;
    o.seed = seed;
    (void)plan_with(ev_, set_, sim, o);
    return sim.calls();
  };
  const auto a = order(Method::rand_phys, 1);
  const auto b = order(Method::rand_phys, 1);
  const auto c = order(Method::rand_phys, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  ASSERT_EQ(a.size(), set_.ranked.size());  // no filter: every collision-free candidate
  std::vector<grasp::Grasp> ranked;
  for (const auto& k : set_.ranked) ranked.push_back(k.grasp);
  EXPECT_NE(a, ranked);
  const auto key = [](const grasp::Grasp& g) { return std::tuple(g.x, g.y, g.theta); };
  std::set<std::tuple<double, double, double>> sa, sr;
  for (const auto& g : a) sa.insert(key(g));
  for (const auto& g : ranked) sr.insert(key(g));
  EXPECT_EQ(sa, sr);
  // rand-fil-phys: the same random order restricted to admissible candidates.
  const auto f = order(Method::rand_fil_phys, 1);
  std::vector<grasp::Grasp> expected;
  const auto adm = admissible_in_rank_order();
  for (const auto& g : a) {
    if (std::find(adm.begin(), adm.end(), g) != adm.end()) expected.push_back(g);
  }
  EXPECT_EQ(f, expected);
}

TEST_F(Planner, AnswerDoesNotDependOnThreads) {
  const std::vector<grasp::Grasp> adm = admissible_in_rank_order();
  const auto verdict = [&](const grasp::Grasp& g) {
    return (g == adm[2] || g == adm[4]) ? physics::Verdict::success : physics::Verdict::failure;
  };
  for (const std::size_t threads : {1u, 2u, 3u, 8u}) {
    FakeSimulator sim(verdict);
    PlannerOptions o;
    o.threads = threads;
    const PlanResult r = plan_with(ev_, set_, sim, o);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(*r.grasp, adm[2]) << threads;
    EXPECT_EQ(r.simulated, 3u) << threads;
    EXPECT_EQ(r.rank, *plan_with(ev_, set_, sim, {}).rank);
  }
}

TEST_F(Planner, PredictedFilterSkipsAdmissibleCandidatesPredictedToFail) {
  grasp::CandidateSet set = set_;
  const std::vector<grasp::Grasp> adm = admissible_in_rank_order();
  for (grasp::Candidate& c : set.ranked) {
    if (c.conditions.reason == grasp::Reason::admissible) c.predicted_success = c.grasp == adm[0] ? 0.005 : 0.5;
  }
  FakeSimulator sim([&](const grasp::Grasp& g) { return g == adm[1] ? physics::Verdict::success : physics::Verdict::failure; });
  const PlanResult r = plan_with(ev_, set, sim, {});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(sim.calls(), std::vector<grasp::Grasp>{adm[1]});
  EXPECT_EQ(r.filtered + r.simulated, *r.rank + 1);
  // no filter below 0, and none for a method that does not filter.
  PlannerOptions off;
  off.min_predicted_success = 0.0;
  FakeSimulator all(sim_verdicts_of(adm[1]));
  EXPECT_EQ(plan_with(ev_, set, all, off).simulated, 2u);
}

TEST_F(Planner, LandingFilterSkipsAdmissibleCandidatesWhoseJawsWouldLand) {
  grasp::CandidateSet set = set_;
  const std::vector<grasp::Grasp> adm = admissible_in_rank_order();
  for (grasp::Candidate& c : set.ranked) {
    if (c.conditions.reason == grasp::Reason::admissible) c.landing_risk = c.grasp == adm[0] || c.grasp == adm[1] ? 0.3 : 0.01;
  }
  FakeSimulator sim(sim_verdicts_of(adm[2]));
  const PlanResult r = plan_with(ev_, set, sim, {});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(sim.calls(), std::vector<grasp::Grasp>{adm[2]});
  EXPECT_EQ(r.landing_filtered, 2u);
  EXPECT_GE(r.filtered, 2u);
  EXPECT_EQ(r.landing_risk, 0.01);
  EXPECT_EQ(r.least_landing_risk, 0.01);
  // without the limit the risky ones are simulated; a method that does not filter ignores it.
  PlannerOptions unlimited;
  unlimited.max_landing_risk = 1.0;
  FakeSimulator all(sim_verdicts_of(adm[2]));
  const PlanResult u = plan_with(ev_, set, all, unlimited);
  EXPECT_EQ(u.simulated, 3u);
  EXPECT_EQ(u.landing_filtered, 0u);
  EXPECT_EQ(u.landing_risk, 0.01);
  PlannerOptions rank_phys;
  rank_phys.method = Method::rank_phys;
  FakeSimulator unfiltered(sim_verdicts_of(adm[0]));
  EXPECT_EQ(plan_with(ev_, set, unfiltered, rank_phys).landing_filtered, 0u);
  // every admissible candidate beyond the limit: nothing simulated, the least risk said.
  for (grasp::Candidate& c : set.ranked) {
    if (c.landing_risk) c.landing_risk = 0.2;
  }
  FakeSimulator none(sim_verdicts_of(adm[2]));
  const PlanResult n = plan_with(ev_, set, none, {});
  EXPECT_FALSE(n.found);
  EXPECT_TRUE(none.calls().empty());
  EXPECT_EQ(n.landing_filtered, adm.size());
  EXPECT_EQ(n.least_landing_risk, 0.2);
}

// simulators of perturbed copies that hold the grasps in `held` (one set per copy).
std::unique_ptr<GraspVerifier> fake_verifier(std::vector<std::vector<grasp::Grasp>> held) {
  std::vector<std::unique_ptr<physics::GraspSimulator>> copies;
  for (auto& h : held) {
    copies.push_back(std::make_unique<FakeSimulator>([h](const grasp::Grasp& g) {
      return std::find(h.begin(), h.end(), g) != h.end() ? physics::Verdict::success : physics::Verdict::failure;
    }));
  }
  return std::make_unique<GraspVerifier>(std::move(copies));
}

TEST_F(Planner, VerificationReturnsTheFirstSuccessThatHoldsOnEveryCopy) {
  const std::vector<grasp::Grasp> adm = admissible_in_rank_order();
  FakeSimulator sim([&](const grasp::Grasp& g) {
    return g == adm[0] || g == adm[2] || g == adm[3] ? physics::Verdict::success : physics::Verdict::failure;
  });
  // adm[0] holds on one copy of three, adm[2] on all three.
  const auto verifier = fake_verifier({{adm[0], adm[2]}, {adm[2]}, {adm[2], adm[3]}});
  EXPECT_EQ(verifier->held(adm[2], ev_.group(), 2), 3u);
  const PlanResult r = plan_with(ev_, set_, sim, {}, verifier.get());
  ASSERT_TRUE(r.found);
  EXPECT_EQ(*r.grasp, adm[2]);
  EXPECT_EQ(r.verified, 2u);
  EXPECT_EQ(r.copies_held, 3u);
  EXPECT_EQ(r.verification_simulations, 6u);
  EXPECT_EQ(r.simulated, 3u + 6u);  // adm[0..2] on the scene, two of them on three copies
}

TEST_F(Planner, VerificationSettlesForTheSturdiestAfterItsBudget) {
  const std::vector<grasp::Grasp> adm = admissible_in_rank_order();
  FakeSimulator sim([&](const grasp::Grasp&) { return physics::Verdict::success; });
  // no grasp holds on all copies; adm[1] on two of three.
  const auto verifier = fake_verifier({{adm[0], adm[1]}, {adm[1]}, {}});
  PlannerOptions o;
  o.verify_candidates = 3;
  const PlanResult r = plan_with(ev_, set_, sim, o, verifier.get());
  ASSERT_TRUE(r.found);
  EXPECT_EQ(*r.grasp, adm[1]);
  EXPECT_EQ(r.copies_held, 2u);
  EXPECT_EQ(r.verified, 3u);
  EXPECT_EQ(*r.rank, 1u);
}

TEST(PlannerMujoco, FindsAGraspOnTheDefaultSceneThatHoldsWhenSimulatedAgain) {
  const model::Scene scene = io::parse_scene(io::default_scene_text(), "default", io::builtin_library());
  const PlanResult r = plan_grasp(scene, {0, 1, 2}, {});
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.simulation.has_value());
  EXPECT_EQ(r.simulation->verdict, physics::Verdict::success);
  EXPECT_EQ(r.simulation->held.size(), 3u);
  const auto sim = physics::make_mujoco_simulator(scene);
  const std::vector<std::size_t> group{0, 1, 2};
  EXPECT_EQ(sim->simulate(*r.grasp, group).verdict, physics::Verdict::success);
  EXPECT_GT(r.timing.planning_s, 0.0);
  EXPECT_LE(r.timing.candidates_s + r.timing.simulator_setup_s, r.timing.planning_s);
  // the same inputs give the same answer, with any thread count.
  PlannerOptions two;
  two.threads = 2;
  const PlanResult again = plan_grasp(scene, {0, 1, 2}, two);
  EXPECT_EQ(*again.grasp, *r.grasp);
  EXPECT_EQ(again.simulated, r.simulated);
  // the paper's area ranking finds one too.
  PlannerOptions area;
  area.ranking = grasp::Ranking::area;
  const PlanResult by_area = plan_grasp(scene, {0, 1, 2}, area);
  ASSERT_TRUE(by_area.found);
  EXPECT_EQ(sim->simulate(*by_area.grasp, group).verdict, physics::Verdict::success);
}

TEST(PlannerMujoco, WithAPoseSigmaTheAnswerIsVerifiedOnPerturbedCopies) {
  const model::Scene scene = io::parse_scene(io::default_scene_text(), "default", io::builtin_library());
  PlannerOptions o;
  o.pose_sigma = model::kCameraPoseSigma;
  const PlanResult r = plan_grasp(scene, {0, 1, 2}, o);
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.copies_held.has_value());
  EXPECT_GE(r.verified, 1u);
  EXPECT_EQ(r.verification_simulations, r.verified * o.verify_copies);
  EXPECT_EQ(r.simulated, r.verification_simulations + r.timing.simulations_s.size());
  // an exact observation needs no verification.
  o.pose_sigma = model::PoseSigma{};
  EXPECT_FALSE(plan_grasp(scene, {0, 1, 2}, o).copies_held.has_value());
}

// the default scene's row of three, 2 mm / 2 degrees: with a pose sigma every admissible
// candidate has its landing risk, and the answer's is within the limit.
TEST(PlannerMujoco, WithAPoseSigmaCandidatesBeyondTheLandingLimitAreNotSimulated) {
  const model::Scene scene = io::parse_scene(io::default_scene_text(), "default", io::builtin_library());
  PlannerOptions o;
  o.pose_sigma = model::PoseSigma{0.002, 0.035};
  o.verify_copies = 0;
  const PlanResult r = plan_grasp(scene, {0, 1}, o);
  ASSERT_TRUE(r.least_landing_risk.has_value());
  if (r.found) {
    ASSERT_TRUE(r.landing_risk.has_value());
    EXPECT_LE(*r.landing_risk, o.max_landing_risk);
  }
  // without a sigma there is no landing risk at all.
  const PlanResult exact = plan_grasp(scene, {0, 1}, {});
  EXPECT_FALSE(exact.landing_risk.has_value());
  EXPECT_FALSE(exact.least_landing_risk.has_value());
  EXPECT_EQ(exact.landing_filtered, 0u);
}

// objects that carry their own sigma make the planner careful without a scene-wide one.
TEST(PlannerMujoco, ObjectsOwnSigmasStandInForTheSceneWideOne) {
  const model::Scene plain = io::parse_scene(io::default_scene_text(), "default", io::builtin_library());
  std::vector<model::SceneObject> objects(plain.objects().begin(), plain.objects().end());
  for (model::SceneObject& o : objects) o.set_observation(model::kCameraPoseSigma, std::nullopt);
  const model::Scene observed = model::Scene::make(objects, plain.gripper());
  PlannerOptions own;
  PlannerOptions told;
  told.pose_sigma = model::kCameraPoseSigma;
  const PlanResult a = plan_grasp(observed, {0, 1, 2}, own);
  const PlanResult b = plan_grasp(plain, {0, 1, 2}, told);
  ASSERT_TRUE(a.found);
  ASSERT_TRUE(b.found);
  EXPECT_TRUE(a.landing_risk.has_value());
  EXPECT_TRUE(a.copies_held.has_value());  // verified on perturbed copies
  // the same sigma, given either way, gives the same plan.
  EXPECT_EQ(*a.grasp, *b.grasp);
  EXPECT_EQ(a.landing_risk, b.landing_risk);
  EXPECT_EQ(a.simulated, b.simulated);
  // and an object's own exact sigma overrides a scene-wide one.
  for (model::SceneObject& o : objects) o.set_observation(model::PoseSigma{}, std::nullopt);
  const PlanResult sure = plan_grasp(model::Scene::make(objects, plain.gripper()), {0, 1, 2}, told);
  EXPECT_FALSE(sure.landing_risk.has_value());
  EXPECT_FALSE(sure.copies_held.has_value());
}

// the analytic stage alone: what plan_grasp would simulate first, and nothing for a group
// no grasp can hold.
TEST(PlannerMujoco, PredictGraspIsTheAnalyticStageOfPlanGrasp) {
  const model::Scene scene = io::parse_scene(io::default_scene_text(), "default", io::builtin_library());
  const std::optional<double> p = predict_grasp(scene, {0, 1, 2}, {});
  ASSERT_TRUE(p.has_value());
  EXPECT_GT(*p, kDefaultMinPredictedSuccess);
  EXPECT_LE(*p, 1.0);
  const PlanResult r = plan_grasp(scene, {0, 1, 2}, {});
  ASSERT_TRUE(r.found && r.predicted_success);
  EXPECT_LE(*r.predicted_success, *p);  // the answer is at most the best the ranking saw
  // the paper's area ranking predicts nothing: a passing candidate counts as sure.
  PlannerOptions area;
  area.ranking = grasp::Ranking::area;
  EXPECT_EQ(predict_grasp(scene, {0, 1, 2}, area), 1.0);

  // two cubes 0.2 m apart: no grasp holds both, so nothing is predicted, and the planner
  // simulates nothing either.
  const model::ObjectShape& cube = *io::builtin_library().find("small_yellow_cube");
  const model::Scene apart = model::Scene::make({model::SceneObject("a", cube, {0.0, 0.0, 0.0}),
                                                 model::SceneObject("b", cube, {0.2, 0.0, 0.0})});
  EXPECT_FALSE(predict_grasp(apart, {0, 1}, {}).has_value());
  const PlanResult none = plan_grasp(apart, {0, 1}, {});
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.simulated, 0u);
  // each cube alone has one.
  EXPECT_TRUE(predict_grasp(apart, {0}, {}).has_value());
  // with a pose sigma the landing filter applies as in plan_grasp.
  PlannerOptions careful;
  careful.pose_sigma = model::kCameraPoseSigma;
  EXPECT_TRUE(predict_grasp(apart, {1}, careful).has_value());
}

TEST(Methods, NamesRoundTrip) {
  for (const auto m : {Method::gp, Method::rand_phys, Method::rank_phys, Method::rand_fil_phys}) {
    EXPECT_EQ(parse_method(to_string(m)), m);
  }
  EXPECT_FALSE(parse_method("gp2").has_value());
  EXPECT_TRUE(ranks(Method::gp) && filters(Method::gp));
  EXPECT_TRUE(!ranks(Method::rand_phys) && !filters(Method::rand_phys));
  EXPECT_TRUE(ranks(Method::rank_phys) && !filters(Method::rank_phys));
  EXPECT_TRUE(!ranks(Method::rand_fil_phys) && filters(Method::rand_fil_phys));
}

}  // namespace
}  // namespace mog::plan
