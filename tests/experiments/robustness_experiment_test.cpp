#include "mog/experiments/robustness_experiment.hpp"

#include <gtest/gtest.h>

#include "mog/experiments/figures.hpp"
#include "mog/experiments/report.hpp"
#include "mog/io/library_json.hpp"

namespace mog::experiments {
namespace {

TEST(RobustnessExperiment, SmallRunIsConsistent) {
  RobustnessExperimentOptions o;
  o.run.object_counts = {3};
  o.run.combinations = 1;
  o.run.scenes_per_combination = 2;
  o.noise = {{}, {0.002, 0.035}};
  o.planners = {{grasp::Ranking::area, false}, {grasp::Ranking::predicted, true}};
  const RobustnessExperimentResult r = run_robustness_experiment(o, io::builtin_library());
  ASSERT_EQ(r.records.size(), 2u * 2u * 2u);
  ASSERT_EQ(r.summaries.size(), 4u);
  for (const RobustnessRecord& rec : r.records) {
    EXPECT_LE(rec.held, rec.found);
    EXPECT_LE(rec.found, rec.planned);
    if (rec.noise == 0) {
      // the exact scene: nothing to resolve, and a grasp that held in planning holds again.
      EXPECT_TRUE(rec.planned);
      EXPECT_EQ(rec.held, rec.found);
      EXPECT_EQ(rec.max_adjustment_m, 0.0);
      EXPECT_EQ(rec.verification_simulations, 0u);
    }
    if (rec.planner == 0) {
      EXPECT_EQ(rec.verification_simulations, 0u);
    }
  }
  // both planners see the same observation.
  for (std::size_t i = 0; i + 1 < r.records.size(); i += 2) {
    EXPECT_EQ(r.records[i].planned, r.records[i + 1].planned);
    EXPECT_EQ(r.records[i].max_adjustment_m, r.records[i + 1].max_adjustment_m);
  }
  EXPECT_EQ(o.planners[1].name(), "predicted+verify");
  const io::Json j = robustness_to_json(r, true);
  EXPECT_EQ(j["results"].size(), 4u);
  EXPECT_EQ(j["records"].size(), 8u);
  EXPECT_EQ(j["results"][1]["planner"], "predicted+verify");
  EXPECT_NE(robustness_plot_svg(r).find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace mog::experiments
