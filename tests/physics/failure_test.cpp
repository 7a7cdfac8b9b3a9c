// Failure kinds: names round-trip, and the sentences are made from the structured fields.

#include "mog/physics/failure.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "mog/physics/grasp_simulator.hpp"
#include "mog/physics/picking_cell.hpp"

namespace mog::physics {
namespace {

TEST(FailureKind, EveryNameRoundTripsAndIsDistinct) {
  std::set<std::string> names;
  for (auto k = static_cast<int>(FailureKind::none); k <= static_cast<int>(FailureKind::unspecified); ++k) {
    const auto kind = static_cast<FailureKind>(k);
    const std::string name(to_string(kind));
    EXPECT_NE(name, "unknown");
    EXPECT_EQ(parse_failure_kind(name), kind) << name;
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_THAT(failure_kind_names(), ::testing::HasSubstr(name));
  }
  EXPECT_EQ(parse_failure_kind("escaped the jaws"), std::nullopt);
  EXPECT_EQ(parse_failure_kind(""), std::nullopt);
}

TEST(FailureKind, SentencesComeFromTheFields) {
  EXPECT_EQ(describe({}), "");
  EXPECT_EQ(describe(Failure::of(FailureKind::escaped, "r_1")), "object r_1 escaped the jaws");
  EXPECT_EQ(describe(Failure::of(FailureKind::jaws_land, "b")), "the open jaws land on object b");
  EXPECT_EQ(describe(Failure::of(FailureKind::not_lifted, "y_2")), "object y_2 was not lifted");
  EXPECT_EQ(describe(Failure::of(FailureKind::out_of_reach, "c")), "object c is out of reach");
  Failure line = Failure::of(FailureKind::not_in_line);
  line.gap_m = 0.012;
  line.required_gap_m = 0.014;
  EXPECT_EQ(describe(line), "the jaws closed to 12.00 mm < h_fmin = 14.00 mm: the objects are not in a line");
  line.kind = FailureKind::gap_too_small;
  EXPECT_EQ(describe(line), "the jaws closed to 12.00 mm, below h_fmin - tolerance = 14.00 mm");
  EXPECT_EQ(describe(Failure::with_detail(FailureKind::broken, "while lifting: NaN")), "while lifting: NaN");
  EXPECT_EQ(describe(Failure::with_detail(FailureKind::mujoco_error, "bad")), "MuJoCo error: bad");
  EXPECT_EQ(describe(Failure::with_detail(FailureKind::unspecified, "the gripper slipped")), "the gripper slipped");
  EXPECT_EQ(describe(Failure::of(FailureKind::nothing_lifted)), "nothing was lifted");
}

TEST(FailureKind, ResultsKeepTheKindAndItsSentenceTogether) {
  SimulationResult r;
  r.set_failure(Failure::of(FailureKind::escaped, "a"));
  EXPECT_EQ(r.failure.kind, FailureKind::escaped);
  EXPECT_EQ(r.reason, "object a escaped the jaws");
  Execution e;
  e.set_failure(Failure::of(FailureKind::dropped));
  EXPECT_EQ(e.failure.kind, FailureKind::dropped);
  EXPECT_EQ(e.reason, "everything lifted fell before the bin");
  e.set_failure({});
  EXPECT_EQ(e.reason, "");
}

}  // namespace
}  // namespace mog::physics
