#include "mog/experiments/records.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "input_error_text.hpp"

#include "mog/io/library_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::experiments {
namespace {

using ::testing::HasSubstr;

const auto error_of = test::input_error_of;

TEST(Records, OptionsRoundTripAndLeaveThreadsOut) {
  PlanningExperimentOptions o;
  o.run.object_counts = {3, 7};
  o.run.combinations = 4;
  o.run.scenes_per_combination = 3;
  o.methods = {plan::Method::rank_phys, plan::Method::gp};
  o.run.seed = 99;
  o.run.threads = 8;
  o.run.candidates.num_positions = 12;
  o.run.physics.criterion = physics::SuccessCriterion::gap;
  o.run.protocol.jitter_m = 0.01;
  const io::Json j = planning_options_to_json(o, io::builtin_library());
  EXPECT_FALSE(j.contains("threads"));
  EXPECT_EQ(j["library"], io::library_fingerprint(io::builtin_library()));
  const PlanningExperimentOptions back = planning_options_from_json(j, "options");
  EXPECT_EQ(planning_options_to_json(back, io::builtin_library()), j);
  EXPECT_EQ(back.methods, o.methods);
  o.run.threads = 1;
  EXPECT_EQ(planning_options_to_json(o, io::builtin_library()), j);  // threads change no result

  ConditionsExperimentOptions c;
  c.run.object_counts = {2};
  c.run.physics.object_friction = 0.01;
  const io::Json k = conditions_options_to_json(c, io::builtin_library());
  EXPECT_EQ(conditions_options_to_json(conditions_options_from_json(k, "options"), io::builtin_library()), k);
  EXPECT_FALSE(k.contains("methods"));
}

TEST(Records, MalformedOptionsNameTheField) {
  io::Json j = conditions_options_to_json({}, io::builtin_library());
  j["object_counts"][1] = 9;
  EXPECT_THAT(error_of([&] { (void)conditions_options_from_json(j, "options"); }),
              HasSubstr("options.object_counts[1]: object counts must be 2 to 7"));
  j = planning_options_to_json({}, io::builtin_library());
  j["methods"][0] = "magic";
  EXPECT_THAT(error_of([&] { (void)planning_options_from_json(j, "options"); }), HasSubstr("options.methods[0]"));
  j.erase("methods");
  EXPECT_THAT(error_of([&] { (void)planning_options_from_json(j, "options"); }), HasSubstr("options.methods: required"));
  j = conditions_options_to_json({}, io::builtin_library());
  j["threads"] = 2;
  EXPECT_THAT(error_of([&] { (void)conditions_options_from_json(j, "options"); }), HasSubstr("options.threads: unknown"));
}

TEST(Records, SceneRecordsRoundTrip) {
  SceneConditionCounts c;
  c.objects = 4;
  c.scene = 17;
  c.counts.candidates = 100;
  c.counts.negatives = 60;
  c.counts.diameter_false_negatives = 1;
  const io::Json j = scene_conditions_to_json(c);
  const SceneConditionCounts back = scene_conditions_from_json(j, "r");
  EXPECT_EQ(scene_conditions_to_json(back), j);
  EXPECT_EQ(back.counts.scenes, 1u);
  EXPECT_EQ(back.counts.objects, 4u);
  io::Json bad = j;
  bad["extra"] = 1;
  EXPECT_THAT(error_of([&] { (void)scene_conditions_from_json(bad, "r"); }), HasSubstr("r.extra: unknown field"));
  bad = j;
  bad.erase("negatives");
  EXPECT_THAT(error_of([&] { (void)scene_conditions_from_json(bad, "r"); }), HasSubstr("r.negatives"));

  const PlanRecord p{5, 3, plan::Method::rand_fil_phys, true, 120, 40, 2, 0, 0.0123456789, {0.001, 0.0025}};
  const io::Json q = plan_record_to_json(p);
  const PlanRecord pb = plan_record_from_json(io::parse_json(q.dump(), "line"), "r");
  EXPECT_EQ(plan_record_to_json(pb), q);
  EXPECT_EQ(pb.planning_time_s, p.planning_time_s);  // through text, exactly
  EXPECT_EQ(pb.simulation_times_s, p.simulation_times_s);
  io::Json badp = q;
  badp["found"] = "yes";
  EXPECT_THAT(error_of([&] { (void)plan_record_from_json(badp, "r"); }), HasSubstr("r.found: must be a boolean"));
}

}  // namespace
}  // namespace mog::experiments
