// The paper's picking tables and the Table 1 experiment at a small size.

#include "mog/io/timing_json.hpp"
#include "mog/experiments/picking_experiment.hpp"

#include <algorithm>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/experiments/report.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "mog/io/library_json.hpp"

namespace mog::experiments {
namespace {

using ::testing::HasSubstr;

TEST(PaperTable, HoldsThePapers33ObjectsApartOnTheTable) {
  const model::ObjectLibrary& lib = io::builtin_library();
  ASSERT_EQ(lib.size(), 34u);
  const std::vector<const model::ObjectShape*> shapes = paper_table_shapes(lib);
  EXPECT_EQ(shapes.size(), 33u);
  for (const model::ObjectShape* s : shapes) EXPECT_NE(s->name, kPaperTableOmittedShape);
  // the omitted shape's footprint is another library shape's.
  const model::ObjectShape* omitted = lib.find(kPaperTableOmittedShape);
  ASSERT_NE(omitted, nullptr);
  EXPECT_EQ(omitted->footprint, lib.find("pink_hex")->footprint);

  for (const ClusterLayout layout : {ClusterLayout::rows, ClusterLayout::scatter}) {
    PaperTableOptions o;
    o.layout = layout;
    const model::Scene t = paper_table(lib, 7, o);
    ASSERT_EQ(t.size(), 33u);
    std::set<std::string> ids;
    for (std::size_t i = 0; i < t.size(); ++i) {
      ids.insert(t.object(i).id());
      for (const geom::Vec2 v : t.object(i).footprint().vertices()) {
        EXPECT_LE(std::abs(v.x), 0.30 + 1e-12);
        EXPECT_LE(std::abs(v.y), 0.20 + 1e-12);
      }
      for (std::size_t j = i + 1; j < t.size(); ++j) {
        EXPECT_GE(geom::distance(t.object(i).footprint().vertices(), t.object(j).footprint().vertices()), 0.001 - 1e-12);
      }
    }
    EXPECT_EQ(ids.size(), 33u);
  }
}

TEST(PaperTable, IsDeterministicForASeedAndDiffersBetweenSeeds) {
  const model::ObjectLibrary& lib = io::builtin_library();
  const model::Scene a = paper_table(lib, 3);
  const model::Scene b = paper_table(lib, 3);
  const model::Scene c = paper_table(lib, 4);
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.object(i).pose(), b.object(i).pose());
    EXPECT_EQ(a.object(i).id(), b.object(i).id());
    differs = differs || !(a.object(i).pose() == c.object(i).pose());
  }
  EXPECT_TRUE(differs);
}

TEST(PaperTable, FewerObjectsAndProtocolGroups) {
  const model::ObjectLibrary& lib = io::builtin_library();
  PaperTableOptions o;
  o.objects = 5;
  EXPECT_EQ(paper_table(lib, 1, o).size(), 5u);
  o.objects = 34;
  EXPECT_THROW(paper_table(lib, 1, o), std::invalid_argument);
  for (std::size_t n = 2; n <= 7; ++n) EXPECT_EQ(paper_group(lib, n, 9).size(), n);
  EXPECT_THROW(paper_group(lib, 8, 9), std::invalid_argument);
}

PickingExperimentOptions small() {
  PickingExperimentOptions o;
  o.tables = 2;
  o.table.objects = 8;
  o.seed = 5;
  return o;
}

// the result without timings.
io::Json counts(const PickingExperimentResult& r) {
  return io::without_timing(picking_to_json(r, true));
}

TEST(PickingExperiment, ASmallRunGivesTheSameCountsWhenRerunAndWithMoreThreads) {
  const model::ObjectLibrary& lib = io::builtin_library();
  const PickingExperimentResult a = run_picking_experiment(small(), lib);
  ASSERT_EQ(a.records.size(), 4u);
  ASSERT_EQ(a.by_mode.size(), 2u);
  const io::Json j = picking_to_json(a, false);
  for (const char* m : {"multi", "single"}) {
    ASSERT_TRUE(j.contains(m)) << m;
    for (const char* k : {"success_rate_percent", "picked_percent", "pph"}) {
      EXPECT_TRUE(j[m][k].contains("mean") && j[m][k].contains("ci95")) << m << " " << k;
    }
    EXPECT_TRUE(j[m].contains("objects_per_successful_attempt"));
    EXPECT_GT(j[m]["attempts"].get<int>(), 0);
  }
  EXPECT_GT(j["pph_ratio"].get<double>(), 0.0);
  for (const PickingRunRecord& r : a.records) EXPECT_GT(r.metrics.objects_picked, 0u);
  // what each mode planned with.
  EXPECT_EQ(j["multi"]["planner"], (io::Json{{"criterion", "lift"}, {"friction_model", "frictionless"},
                                              {"object_orientations", false}}));
  EXPECT_EQ(j["single"]["planner"]["friction_model"], "frictionless");

  PickingExperimentOptions o = small();
  o.threads = 2;
  const PickingExperimentResult b = run_picking_experiment(o, lib);
  EXPECT_EQ(counts(b), counts(a));
  EXPECT_EQ(counts(run_picking_experiment(small(), lib)), counts(a));
  EXPECT_THAT(picking_to_csv(a), HasSubstr("table,mode,attempts"));
}

}  // namespace
}  // namespace mog::experiments
