#include "mog/experiments/ranking_fit.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/model/input_error.hpp"
#include "mog/model/rng.hpp"

namespace mog::experiments {
namespace {

using ::testing::HasSubstr;

// candidates that succeed exactly when min_share (feature 1) exceeds 0.3.
std::vector<LabelledCandidate> synthetic(std::size_t n) {
  model::Rng rng(4);
  std::vector<LabelledCandidate> out;
  for (std::size_t i = 0; i < n; ++i) {
    LabelledCandidate c{.objects = 3, .scene = i / 10, .candidate = static_cast<std::uint32_t>(i), .admissible = true};
    for (double& f : c.features) f = rng.uniform();
    c.verdict = c.features[1] > 0.3 ? physics::Verdict::success : physics::Verdict::failure;
    out.push_back(c);
  }
  // neither an inadmissible nor an inconclusive candidate is fitted on.
  out.push_back({.objects = 3, .scene = 99, .candidate = 0, .admissible = false, .verdict = physics::Verdict::success});
  out.push_back({.objects = 3, .scene = 99, .candidate = 1, .admissible = true, .verdict = physics::Verdict::inconclusive});
  return out;
}

TEST(RankingFit, LearnsAThresholdAndIsDeterministic) {
  const std::vector<LabelledCandidate> data = synthetic(400);
  const RankingFitOptions o{.rounds = 30, .max_depth = 2};
  const RankingFit fit = fit_success_model(data, o, "synthetic");
  EXPECT_EQ(fit.samples, 400u);
  EXPECT_GT(fit.successes, 200u);
  EXPECT_LT(fit.log_loss, 0.2);
  EXPECT_EQ(fit.model.trees().size(), 30u);
  EXPECT_EQ(fit.model.about(), "synthetic");
  grasp::CandidateFeatures low{}, high{};
  low[1] = 0.1;
  high[1] = 0.8;
  EXPECT_LT(fit.model.predict(low), 0.2);
  EXPECT_GT(fit.model.predict(high), 0.8);
  EXPECT_EQ(fit_success_model(data, o, "synthetic").model.to_text(), fit.model.to_text());
  // the text form reads back to the same predictions.
  const grasp::SuccessModel back = grasp::SuccessModel::parse(fit.model.to_text(), "m.txt");
  EXPECT_EQ(back.predict(high), fit.model.predict(high));
}

TEST(RankingFit, NothingToFitIsAnInputError) {
  std::vector<LabelledCandidate> none(3);
  EXPECT_THROW((void)fit_success_model(none, {}, ""), InputError);
}

TEST(RankingFit, CsvRoundTripsExactly) {
  const std::vector<LabelledCandidate> data = synthetic(20);
  const std::string csv = labelled_candidates_to_csv(data);
  const std::vector<LabelledCandidate> back = parse_labelled_candidates_csv(csv, "d.csv");
  ASSERT_EQ(back.size(), data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    EXPECT_EQ(back[i].features, data[i].features);
    EXPECT_EQ(back[i].verdict, data[i].verdict);
    EXPECT_EQ(back[i].admissible, data[i].admissible);
    EXPECT_EQ(back[i].candidate, data[i].candidate);
  }
  EXPECT_EQ(labelled_candidates_to_csv(back), csv);
}

TEST(RankingFit, BadCsvNamesFileAndLine) {
  const std::string csv = labelled_candidates_to_csv(synthetic(3));
  const auto fails = [](const std::string& text, const std::string& what) {
    try {
      (void)parse_labelled_candidates_csv(text, "d.csv");
      ADD_FAILURE() << what;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(what));
    }
  };
  fails("", "d.csv: line 0: is empty");
  fails("a,b\n", "line 1: expected the header");
  const std::string header = csv.substr(0, csv.find('\n') + 1);
  fails(header + "3,0,1,1,success,0.5\n", "line 2: expected 19 values, got 6");
  std::string bad = csv;
  bad.replace(bad.find("success"), 7, "maybe!!");
  fails(bad, "unknown verdict \"maybe!!\"");
}

}  // namespace
}  // namespace mog::experiments
