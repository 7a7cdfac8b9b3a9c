#include <gtest/gtest.h>

#include "mog/experiments/conditions_experiment.hpp"
#include "mog/experiments/planning_experiment.hpp"
#include "mog/experiments/report.hpp"
#include "mog/experiments/statistics.hpp"
#include "mog/io/library_json.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::experiments {
namespace {

TEST(Statistics, Summary) {
  const std::vector<double> v{4, 1, 3, 2};
  const Summary s = summarize(v);
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 4);
  EXPECT_NEAR(s.ci95, 1.96 * std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
  EXPECT_EQ(summarize({}).n, 0u);
}

TEST(PlanningExperiment, SmallRunIsConsistent) {
  PlanningExperimentOptions o;
  o.run.object_counts = {3};
  o.run.combinations = 1;
  o.run.scenes_per_combination = 2;
  o.methods = {plan::Method::gp, plan::Method::rand_phys};
  const PlanningExperimentResult r = run_planning_experiment(o, io::builtin_library());
  ASSERT_EQ(r.records.size(), 4u);
  ASSERT_EQ(r.by_method.size(), 2u);
  EXPECT_EQ(r.by_method[0].plans, 2u);
  EXPECT_GT(r.speedup_gp_over_rand_phys, 0.0);
  // both methods search the same candidates, so they agree on whether a grasp exists.
  for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(r.records[2 * k].found, r.records[2 * k + 1].found);
  EXPECT_EQ(r.missed_by_gp, 0u);
  const io::Json j = planning_to_json(r, true);
  EXPECT_EQ(j["records"].size(), 4u);
  EXPECT_EQ(planning_to_csv(r).substr(0, 7), "objects");
}

TEST(ConditionsExperiment, CountsAddUpAndHaveNoFalseNegatives) {
  ConditionsExperimentOptions o;
  o.run.object_counts = {3, 7};
  o.run.combinations = 1;
  o.run.scenes_per_combination = 1;
  o.run.threads = 2;
  const ConditionsExperimentResult r = run_conditions_experiment(o, io::builtin_library());
  ASSERT_EQ(r.by_objects.size(), 2u);
  const ConditionCounts& c = r.overall;
  EXPECT_EQ(c.scenes, 2u);
  EXPECT_EQ(c.successes + c.negatives + c.inconclusive, c.candidates);
  EXPECT_LE(c.either_predicted, c.negatives);
  EXPECT_EQ(c.area_predicted + c.diameter_predicted - c.both_predicted, c.either_predicted);
  EXPECT_GT(c.either_predicted, 0u);
  // the lift criterion keeps the conditions necessary: the filter never rejects a success.
  EXPECT_EQ(c.false_negatives, 0u);
  const io::Json j = conditions_to_json(r);
  EXPECT_EQ(j["by_objects"].size(), 2u);
}

TEST(ConditionsExperiment, TheFrictionalConditionsNeverRejectASuccess) {
  // friction may hold a group that never lines up (criterion lift-frictional): it
  // succeeds more often, and never where the frictional set's area condition fails (the
  // diameter condition, which friction makes unnecessary, is not applied).
  ConditionsExperimentOptions o;
  o.run.object_counts = {3, 5};
  o.run.combinations = 1;
  o.run.scenes_per_combination = 2;
  o.run.threads = 2;
  const ConditionsExperimentResult frictionless = run_conditions_experiment(o, io::builtin_library());
  o.run.physics = physics::with_friction_model(o.run.physics, physics::FrictionModel::frictional);
  const ConditionsExperimentResult frictional = run_conditions_experiment(o, io::builtin_library());
  EXPECT_EQ(frictional.overall.candidates, frictionless.overall.candidates);
  EXPECT_GE(frictional.overall.successes, frictionless.overall.successes);
  EXPECT_GT(frictional.overall.successes, 0u);
  EXPECT_EQ(frictional.overall.false_negatives, 0u);
  EXPECT_EQ(frictional.overall.area_false_negatives, 0u);
  // the frictional set admits what the diameter condition alone rejects.
  EXPECT_EQ(plan::condition_set(o.run.physics), grasp::ConditionSet::frictional);
}

TEST(ConditionsExperiment, TheDiameterConditionIsNotNecessaryUnderFriction) {
  // the scenes where friction holds a pair that fails the diameter condition: 2 and 3
  // objects of the protocol (seed 2022, draws 0-9, 2 placements: 16 such successes).
  ConditionsExperimentOptions o;
  o.run.object_counts = {2};
  o.run.combinations = 10;
  o.run.scenes_per_combination = 2;
  o.run.threads = 2;
  o.run.physics = physics::with_friction_model(o.run.physics, physics::FrictionModel::frictional);
  const ConditionsExperimentResult r = run_conditions_experiment(o, io::builtin_library());
  EXPECT_GT(r.overall.diameter_false_negatives, 0u);
  EXPECT_EQ(r.overall.false_negatives, 0u);
}

}  // namespace
}  // namespace mog::experiments
