// Every experiment on the scene runner: its 2-shard run, merged from the shards' results
// folders, gives the outputs of the unsharded run (counts and records; timings aside).

#include "mog/io/timing_json.hpp"
#include "mog/experiments/registry.hpp"

#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>

#include "mog/experiments/conditions_experiment.hpp"
#include "mog/experiments/picking_records.hpp"
#include "mog/experiments/planning_experiment.hpp"
#include "mog/model/input_error.hpp"
#include "mog/io/library_json.hpp"
#include "temp_folder.hpp"

namespace mog::experiments {
namespace {

using RegistryTest = test::TempFolderTest;


// the CSV without its column named `column`.
std::string without_column(const std::string& csv, const std::string& column) {
  std::istringstream lines(csv);
  std::string line, out;
  std::size_t drop = std::string::npos;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (drop == std::string::npos) drop = static_cast<std::size_t>(std::find(cells.begin(), cells.end(), column) - cells.begin());
    if (drop < cells.size()) cells.erase(cells.begin() + static_cast<std::ptrdiff_t>(drop));
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i > 0 ? "," : "") + cells[i];
    out += '\n';
  }
  return out;
}

void expect_shards_merge_to_the_whole_run(const SceneExperiment& e, const std::vector<std::string>& dirs,
                                          bool timed) {
  const ExperimentKind* kind = find_experiment_kind(e.name);
  ASSERT_NE(kind, nullptr) << e.name;
  const SceneRun whole = run_scenes(e, {});
  for (std::size_t i = 0; i < dirs.size(); ++i) (void)run_scenes(e, {.shard = {i, dirs.size()}, .results_dir = dirs[i]});
  const MergedResults merged = merge_results(dirs);
  ASSERT_TRUE(merged.missing.empty());
  ASSERT_EQ(merged.scenes.size(), whole.scenes.size());
  for (std::size_t k = 0; k < whole.scenes.size(); ++k) {
    EXPECT_EQ(io::without_timing(merged.scenes[k].records), io::without_timing(whole.scenes[k].records)) << "scene " << k;
  }
  const ExperimentOutputs a = kind->outputs(e.options, whole.scenes);
  const ExperimentOutputs b = kind->outputs(merged.header.options, merged.scenes);
  EXPECT_EQ(io::without_timing(b.summary), io::without_timing(a.summary));
  EXPECT_EQ(io::without_timing(b.document), io::without_timing(a.document));
  if (timed) {
    const auto untimed = [](const std::string& csv) {
      return without_column(without_column(without_column(csv, "planning_time_s"), "planning_time_mean_s"), "pph");
    };
    EXPECT_EQ(untimed(b.csv), untimed(a.csv));
  } else {
    EXPECT_EQ(b.csv, a.csv);
    EXPECT_EQ(b.plot_svg, a.plot_svg);
    EXPECT_EQ(b.summary, a.summary);
  }
}

TEST(Registry, KnowsTheExperiments) {
  ASSERT_EQ(experiment_kinds().size(), 4u);
  EXPECT_NE(find_experiment_kind("conditions"), nullptr);
  EXPECT_NE(find_experiment_kind("perception"), nullptr);
  EXPECT_NE(find_experiment_kind("planning"), nullptr);
  EXPECT_NE(find_experiment_kind("picking"), nullptr);
  EXPECT_EQ(find_experiment_kind("magic"), nullptr);
}

TEST(WithoutColumn, DropsOneColumn) {
  EXPECT_EQ(without_column("a,b,c\n1,2,3\n", "b"), "a,c\n1,3\n");
  EXPECT_EQ(without_column("a,b,c\n1,2,3\n", "c"), "a,b\n1,2\n");
}

TEST_F(RegistryTest, ConditionsTwoShardsMergeToTheWholeRun) {
  ConditionsExperimentOptions o;
  o.run.object_counts = {2, 6};
  o.run.combinations = 1;
  o.run.scenes_per_combination = 2;
  o.run.threads = 2;
  o.run.candidates.num_positions = 20;
  o.run.candidates.num_orientations = 4;
  expect_shards_merge_to_the_whole_run(conditions_scene_experiment(o, io::builtin_library()), {path("a"), path("b")},
                                       false);
}

TEST_F(RegistryTest, PlanningTwoShardsMergeToTheWholeRun) {
  PlanningExperimentOptions o;
  o.run.object_counts = {3, 5};
  o.run.combinations = 1;
  o.run.scenes_per_combination = 2;
  o.methods = {plan::Method::gp, plan::Method::rand_phys};
  expect_shards_merge_to_the_whole_run(planning_scene_experiment(o, io::builtin_library()), {path("a"), path("b")},
                                       true);
}

TEST_F(RegistryTest, PickingTwoShardsMergeToTheWholeRun) {
  PickingExperimentOptions o;
  o.tables = 3;
  o.table.objects = 6;
  o.seed = 9;
  o.threads = 2;
  expect_shards_merge_to_the_whole_run(picking_scene_experiment(o, io::builtin_library()), {path("a"), path("b")}, true);
}

TEST(PickingRecords, OptionsAndRecordsRoundTrip) {
  PickingExperimentOptions o;
  o.tables = 7;
  o.seed = 3;
  o.modes = {pick::PickMode::single};
  o.table.layout = ClusterLayout::scatter;
  o.table.objects = 12;
  o.picking.camera.noise = {0.001, 0.02};
  o.picking.motion_time_s = 8.0;
  o.cell.arm_speed_mps = 0.7;
  o.cell.physics.object_friction = 0.2;
  const io::Json j = picking_experiment_options_to_json(o, io::builtin_library());
  const PickingExperimentOptions back = picking_experiment_options_from_json(j, "options");
  EXPECT_EQ(picking_experiment_options_to_json(back, io::builtin_library()), j);
  EXPECT_EQ(back.modes.size(), 1u);
  EXPECT_EQ(back.table.layout, ClusterLayout::scatter);
  EXPECT_THROW(picking_experiment_options_from_json(io::Json{{"tables", 1}}, "options"), InputError);
  // the friction model: null (the mode's) or given, told apart in the results folder.
  EXPECT_TRUE(j["picking"]["friction_model"].is_null());
  EXPECT_FALSE(back.picking.friction_model);
  o.picking.friction_model = physics::FrictionModel::frictionless;
  const io::Json given = picking_experiment_options_to_json(o, io::builtin_library());
  EXPECT_NE(given, j);
  EXPECT_EQ(picking_experiment_options_from_json(given, "options").picking.friction_model,
            physics::FrictionModel::frictionless);
  io::Json sticky = given;
  sticky["picking"]["friction_model"] = "sticky";
  try {
    (void)picking_experiment_options_from_json(sticky, "options");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "options.picking.friction_model");
  }

  PickingRunRecord r;
  r.table = 4;
  r.mode = pick::PickMode::single;
  r.metrics.attempts = 9;
  r.metrics.pph = 123.5;
  r.stop = pick::StopReason::no_grasp;
  r.failures["jaws_landed: the open jaws land on object X"] = 2;
  const io::Json rj = picking_run_record_to_json(r);
  EXPECT_EQ(picking_run_record_to_json(picking_run_record_from_json(rj, "r")), rj);
  io::Json bad = rj;
  bad["stop"] = "bored";
  EXPECT_THROW(picking_run_record_from_json(bad, "r"), InputError);
}

}  // namespace
}  // namespace mog::experiments
