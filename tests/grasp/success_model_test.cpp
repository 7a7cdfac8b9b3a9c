#include "mog/grasp/success_model.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/model/input_error.hpp"

namespace mog::grasp {
namespace {

using ::testing::HasSubstr;

// one split on feature 1 (min_share) at 0.25, and a constant tree.
SuccessModel two_trees() {
  SuccessModel::Tree split(3);
  split[0] = {.feature = 1, .threshold = 0.25f, .yes = 1, .no = 2};
  split[1].value = -2.0f;
  split[2].value = 1.5f;
  SuccessModel::Tree constant(1);
  constant[0].value = 0.25f;
  return {"test model", 0.5, {split, constant}};
}

TEST(SuccessModel, SumsLeavesAndSquashes) {
  const SuccessModel m = two_trees();
  CandidateFeatures f{};
  f[1] = 0.1;  // below the threshold: the yes branch
  EXPECT_DOUBLE_EQ(m.margin(f), 0.5 - 2.0 + 0.25);
  EXPECT_DOUBLE_EQ(m.predict(f), 1.0 / (1.0 + std::exp(-(0.5 - 2.0 + 0.25))));
  f[1] = 0.25;  // not below: the no branch
  EXPECT_DOUBLE_EQ(m.margin(f), 0.5 + 1.5 + 0.25);
}

TEST(SuccessModel, TextRoundTripsExactly) {
  const SuccessModel m = two_trees();
  const std::string text = m.to_text();
  const SuccessModel back = SuccessModel::parse(text, "m.txt");
  EXPECT_EQ(back.to_text(), text);
  EXPECT_EQ(back.about(), "test model");
  EXPECT_EQ(back.trees().size(), 2u);
  CandidateFeatures f{};
  f[1] = 0.3;
  EXPECT_EQ(back.predict(f), m.predict(f));
}

TEST(SuccessModel, MalformedTextNamesTheLine) {
  std::string text = two_trees().to_text();
  const auto fails = [](const std::string& t, const std::string& what) {
    try {
      (void)SuccessModel::parse(t, "m.txt");
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "m.txt");
      EXPECT_THAT(e.what(), HasSubstr(what));
    }
  };
  fails("not a model\n", "not a mog success model");
  std::string other = text;
  other.replace(other.find("turn_max"), 8, "turn_min");
  fails(other, "reads other features");
  std::string bad = text;
  bad.replace(bad.find("leaf -2"), 7, "leaf x2");
  fails(bad, "line 7: expected a number, got \"x2\"");
  std::string loop = text;
  loop.replace(loop.find("split 1 0.25 1 2"), 16, "split 1 0.25 0 2");
  fails(loop, "node 0 is not a valid split");
  fails(text.substr(0, text.find("leaf 1.5")), "ends before a tree's nodes");
}

TEST(SuccessModel, TheBuiltInModelParses) {
  const SuccessModel& m = builtin_success_model();
  EXPECT_FALSE(m.trees().empty());
  EXPECT_THAT(m.about(), HasSubstr("mog experiment fit-ranking"));
  const CandidateFeatures f{};
  const double p = m.predict(f);
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 1.0);
}

}  // namespace
}  // namespace mog::grasp
