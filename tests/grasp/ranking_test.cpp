#include "mog/grasp/ranking.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"

namespace mog::grasp {
namespace {

// predicts from min_share alone: the larger, the likelier (monotone, several levels).
SuccessModel by_min_share() {
  SuccessModel::Tree t(7);
  t[0] = {.feature = 1, .threshold = 0.2f, .yes = 1, .no = 2};
  t[1] = {.feature = 1, .threshold = 0.1f, .yes = 3, .no = 4};
  t[2] = {.feature = 1, .threshold = 0.5f, .yes = 5, .no = 6};
  t[3].value = -3.0f;
  t[4].value = -1.0f;
  t[5].value = 1.0f;
  t[6].value = 3.0f;
  return {"by min_share", 0.0, {t}};
}

class Ranking_ : public ::testing::Test {
 protected:
  Ranking_()
      : scene_(io::parse_scene(io::default_scene_text(), "default", io::builtin_library())),
        ev_(scene_, {0, 1, 2}) {}
  model::Scene scene_;
  GraspEvaluator ev_;
};

TEST_F(Ranking_, AreaKeepsThePapersOrder) {
  CandidateSet set = generate_candidates(ev_);
  const CandidateSet before = set;
  rank_candidates(ev_, set, {.ranking = Ranking::area});
  ASSERT_EQ(set.ranked.size(), before.ranked.size());
  for (std::size_t i = 0; i < set.ranked.size(); ++i) {
    EXPECT_EQ(set.ranked[i].index, before.ranked[i].index);
    EXPECT_FALSE(set.ranked[i].predicted_success.has_value());
  }
}

TEST_F(Ranking_, PredictedPutsAdmissibleFirstByPredictionThenTheRestByArea) {
  const SuccessModel model = by_min_share();
  CandidateSet set = generate_candidates(ev_);
  const CandidateSet by_area = set;
  rank_candidates(ev_, set, {.ranking = Ranking::predicted, .model = &model});
  ASSERT_EQ(set.ranked.size(), by_area.ranked.size());
  const auto admissible = [](const Candidate& c) { return c.conditions.reason == Reason::admissible; };
  const auto n_adm = static_cast<std::size_t>(std::count_if(set.ranked.begin(), set.ranked.end(), admissible));
  ASSERT_GT(n_adm, 3u);
  const FeatureExtractor fx(ev_);
  for (std::size_t i = 0; i < set.ranked.size(); ++i) {
    const Candidate& c = set.ranked[i];
    ASSERT_EQ(admissible(c), i < n_adm) << i;
    ASSERT_EQ(c.predicted_success.has_value(), admissible(c));
    if (!admissible(c)) continue;
    EXPECT_EQ(*c.predicted_success, model.predict(fx.features(set, c)));
    if (i > 0) {
      EXPECT_GE(*set.ranked[i - 1].predicted_success, *c.predicted_success);
    }
  }
  // within one predicted level, and among the inadmissible, the area order stands.
  const auto area_position = [&](std::uint32_t index) {
    for (std::size_t k = 0; k < by_area.ranked.size(); ++k) {
      if (by_area.ranked[k].index == index) return k;
    }
    return by_area.ranked.size();
  };
  for (std::size_t i = 1; i < set.ranked.size(); ++i) {
    const Candidate& a = set.ranked[i - 1];
    const Candidate& b = set.ranked[i];
    if (a.predicted_success == b.predicted_success) {
      EXPECT_LT(area_position(a.index), area_position(b.index));
    }
  }
}

// with landing risks the order is by the chance of landing in free space and holding;
// candidates beyond the limit are not predicted and go after the predicted ones.
TEST_F(Ranking_, ALandingRiskWeighsThePrediction) {
  const SuccessModel model = by_min_share();
  CandidateSet plain = generate_candidates(ev_);
  rank_candidates(ev_, plain, {.ranking = Ranking::predicted, .model = &model});
  ASSERT_TRUE(plain.ranked[0].predicted_success.has_value());
  const std::uint32_t best = plain.ranked[0].index;

  CandidateSet set = generate_candidates(ev_);
  for (Candidate& c : set.ranked) {
    if (c.conditions.reason == Reason::admissible) c.landing_risk = c.index == best ? 0.9 : 0.0;
  }
  rank_candidates(ev_, set, {.ranking = Ranking::predicted, .model = &model});
  EXPECT_NE(set.ranked[0].index, best);
  const auto key = [](const Candidate& c) { return c.predicted_success.value_or(-1.0) * (1.0 - c.landing_risk.value_or(0.0)); };
  for (std::size_t i = 1; i < set.ranked.size(); ++i) {
    if (set.ranked[i].predicted_success) {
      EXPECT_GE(key(set.ranked[i - 1]), key(set.ranked[i]));
    }
  }
  // beyond the limit: no prediction, after every predicted candidate.
  CandidateSet limited = generate_candidates(ev_);
  for (Candidate& c : limited.ranked) {
    if (c.conditions.reason == Reason::admissible) c.landing_risk = c.index == best ? 0.9 : 0.0;
  }
  rank_candidates(ev_, limited, {.ranking = Ranking::predicted, .model = &model, .robustness = std::nullopt, .max_landing_risk = 0.5});
  bool seen_unpredicted = false;
  for (const Candidate& c : limited.ranked) {
    if (c.index == best) {
      EXPECT_FALSE(c.predicted_success.has_value());
    }
    if (!c.predicted_success) seen_unpredicted = true;
    if (seen_unpredicted) {
      EXPECT_FALSE(c.predicted_success.has_value());
    }
  }
}

// the order and the predictions as computed one candidate at a time: each admissible
// candidate's features and prediction alone, then a stable sort by the key.
std::vector<Candidate> one_at_a_time(const GraspEvaluator& ev, CandidateSet set, const SuccessModel& model) {
  const FeatureExtractor fx(ev);
  for (Candidate& c : set.ranked) {
    if (c.conditions.reason == Reason::admissible) c.predicted_success = model.predict(fx.features(set, c));
  }
  const auto key = [](const Candidate& c) {
    return c.predicted_success ? *c.predicted_success * (1.0 - c.landing_risk.value_or(0.0)) : -1.0;
  };
  std::stable_sort(set.ranked.begin(), set.ranked.end(), [&](const Candidate& a, const Candidate& b) { return key(a) > key(b); });
  return set.ranked;
}

TEST_F(Ranking_, PredictedIsTheOrderOfOneCandidateAtATime) {
  const SuccessModel coarse = by_min_share();  // many ties
  std::size_t compared = 0;
  for (const std::vector<std::size_t>& group : std::vector<std::vector<std::size_t>>{{0, 1, 2}, {0, 1}, {1, 2}, {2}}) {
    const GraspEvaluator ev(scene_, group);
    for (const SuccessModel* model : {&builtin_success_model(), &coarse}) {
      for (const std::uint64_t seed : {1u, 2u}) {
        CandidateSet set = generate_candidates(ev, {.scheme = PositionScheme::random, .num_positions = 200,
                                                    .num_orientations = 9, .seed = seed});
        if (seed == 2) {
          for (Candidate& c : set.ranked) c.landing_risk = 0.01 * static_cast<double>(c.index % 7);
        }
        const std::vector<Candidate> expected = one_at_a_time(ev, set, *model);
        rank_candidates(ev, set, {.ranking = Ranking::predicted, .model = model});
        ASSERT_EQ(set.ranked.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
          ASSERT_EQ(set.ranked[i].index, expected[i].index) << i;
          ASSERT_EQ(set.ranked[i].predicted_success, expected[i].predicted_success) << i;
          if (expected[i].predicted_success) ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 500u);
}

TEST(Ranking, Names) {
  EXPECT_EQ(parse_ranking("area"), Ranking::area);
  EXPECT_EQ(parse_ranking("predicted"), Ranking::predicted);
  EXPECT_FALSE(parse_ranking("best").has_value());
  EXPECT_EQ(to_string(Ranking::predicted), "predicted");
}

}  // namespace
}  // namespace mog::grasp
