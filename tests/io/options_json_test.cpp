#include "mog/io/options_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/model/input_error.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;

TEST(OptionsJson, PhysicsRoundTripsEveryField) {
  physics::PhysicsOptions o;
  o.criterion = physics::SuccessCriterion::gap;
  o.planar_objects = false;
  o.timestep_s = 0.00025;
  o.frame_interval_s = 0.02;
  o.object_friction = 0.01;
  o.stop_on_escape = false;
  const Json j = physics_options_to_json(o);
  EXPECT_EQ(j["criterion"], "gap");
  EXPECT_EQ(j.size(), 31u);  // criterion, 5 booleans and 25 numbers
  const physics::PhysicsOptions back = physics_options_from_json(j, "physics");
  EXPECT_EQ(physics_options_to_json(back), j);
  EXPECT_EQ(back.timestep_s, 0.00025);
  EXPECT_FALSE(back.planar_objects);
  EXPECT_FALSE(back.stop_on_escape);
  // absent fields keep their defaults
  EXPECT_EQ(physics_options_from_json(Json::object(), "p").timestep_s, physics::PhysicsOptions{}.timestep_s);
}

TEST(OptionsJson, ReferencePresetRoundTripsAndDiffersFromTheDefault) {
  const physics::PhysicsOptions ref = physics::reference_physics_options();
  const Json j = physics_options_to_json(ref);
  EXPECT_EQ(j["criterion"], "gap");
  EXPECT_EQ(j["object_mass_kg"], 2.0);
  EXPECT_EQ(j["jaw_mass_kg"], 1000.0);
  EXPECT_EQ(j["fixed_close_duration_s"], 3.0);
  EXPECT_EQ(j["damped_jaws"], false);
  EXPECT_EQ(j["hollow_objects"], ref.hollow_objects);
  EXPECT_EQ(physics_options_to_json(physics_options_from_json(j, "physics")), j);
  // a results folder of each preset tells them apart.
  EXPECT_NE(physics_options_to_json(physics::PhysicsOptions{}), j);
  EXPECT_EQ(physics_options_to_json(*physics::physics_preset("mog")), physics_options_to_json(physics::PhysicsOptions{}));
  EXPECT_EQ(physics_options_to_json(*physics::physics_preset("reference")), j);
  EXPECT_FALSE(physics::physics_preset("nonsense").has_value());
}

TEST(OptionsJson, PhysicsRejectsWhatItDoesNotKnow) {
  const auto error = [](const Json& j) {
    try {
      (void)physics_options_from_json(j, "options.physics");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(error({{"criterion", "magic"}}), HasSubstr("options.physics.criterion: must be"));
  EXPECT_THAT(error({{"timestep", 1}}), HasSubstr("unknown field"));
  EXPECT_THAT(error({{"timestep_s", "fast"}}), HasSubstr("options.physics.timestep_s: must be a number"));
  EXPECT_THAT(error({{"planar_objects", 1}}), HasSubstr("must be a boolean"));
  EXPECT_THAT(error(Json::array()), HasSubstr("must be an object"));
}

TEST(OptionsJson, CandidatesRoundTrip) {
  grasp::CandidateOptions o;
  o.scheme = grasp::PositionScheme::random;
  o.num_positions = 33;
  o.num_orientations = 5;
  o.seed = 12;
  o.object_orientations = true;
  const Json j = candidate_options_to_json(o);
  EXPECT_EQ(candidate_options_to_json(candidate_options_from_json(j, "c")), j);
  EXPECT_TRUE(candidate_options_from_json(j, "c").object_orientations);
  EXPECT_FALSE(candidate_options_from_json(Json::object(), "c").object_orientations);
  EXPECT_THROW((void)candidate_options_from_json({{"object_orientations", 1}}, "c"), InputError);
  EXPECT_THROW((void)candidate_options_from_json({{"scheme", "hex"}}, "c"), InputError);
  EXPECT_THROW((void)candidate_options_from_json({{"positions", -1}}, "c"), InputError);
  EXPECT_THROW((void)candidate_options_from_json({{"positions", 1.5}}, "c"), InputError);
  EXPECT_THROW((void)candidate_options_from_json({{"extra", 1}}, "c"), InputError);
}

}  // namespace
}  // namespace mog::io
