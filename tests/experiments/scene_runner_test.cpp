#include "mog/experiments/scene_runner.hpp"

#include <set>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "input_error_text.hpp"

#include "mog/model/input_error.hpp"
#include "temp_folder.hpp"

namespace mog::experiments {
namespace {

using ::testing::HasSubstr;
using SceneRunnerTest = test::TempFolderTest;

// a toy experiment: scene s's records are {"s": s, "square": s * s * factor}; `calls`
// counts the scenes run, and a scene equal to `fail_at` throws, like a kill mid-run.
struct Toy {
  std::size_t scenes = 10;
  std::uint64_t factor = 3;
  std::size_t fail_at = static_cast<std::size_t>(-1);
  std::shared_ptr<std::vector<std::size_t>> calls = std::make_shared<std::vector<std::size_t>>();

  SceneExperiment experiment() const {
    SceneExperiment e;
    e.name = "toy";
    e.options = io::Json{{"factor", factor}};
    e.scenes = scenes;
    e.run_scene = [calls = calls, factor = factor, fail_at = fail_at](std::size_t s) {
      if (s == fail_at) throw std::runtime_error("killed");
      calls->push_back(s);
      return io::Json{{"s", s}, {"square", s * s * factor}};
    };
    return e;
  }
};

const auto error_of = test::input_error_of;

TEST(Shard, ParsesIOfN) {
  const Shard s = parse_shard("2/5", "--shard");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_EQ(to_string(s), "2/5");
  for (const char* bad : {"", "1", "5/5", "0/0", "-1/2", "a/2", "1/", "/2", "1/2/3", "0/100001"}) {
    EXPECT_THROW((void)parse_shard(bad, "--shard"), InputError) << bad;
  }
  EXPECT_THAT(error_of([] { (void)parse_shard("3/3", "--shard"); }), HasSubstr("--shard: expected I/N"));
}

TEST(Shard, TheShardsOfARunPartitionItsScenes) {
  for (const std::size_t scenes : {0u, 1u, 7u, 1200u}) {
    for (const std::size_t n : {1u, 2u, 3u, 8u, 13u}) {
      std::vector<int> owners(scenes, 0);
      std::size_t sizes = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Shard s{i, n};
        for (std::size_t k = 0; k < scenes; ++k) owners[k] += s.contains(k) ? 1 : 0;
        sizes += s.size(scenes);
        EXPECT_LE(s.size(scenes), scenes / n + 1);
      }
      EXPECT_EQ(sizes, scenes);
      for (const int o : owners) EXPECT_EQ(o, 1);
    }
  }
}

TEST_F(SceneRunnerTest, ShardsMergeToTheWholeRun) {
  const Toy toy;
  const SceneRun whole = run_scenes(toy.experiment(), {});
  ASSERT_EQ(whole.scenes.size(), 10u);
  std::vector<std::string> dirs;
  for (std::size_t i = 0; i < 3; ++i) {
    dirs.push_back(path("shard" + std::to_string(i)));
    const SceneRun part = run_scenes(toy.experiment(), {.shard = {i, 3}, .results_dir = dirs.back()});
    EXPECT_EQ(part.scenes.size(), (Shard{i, 3}.size(10)));
    for (const SceneRecords& s : part.scenes) EXPECT_EQ(s.scene % 3, i);
  }
  const MergedResults m = merge_results(std::vector<std::string>{dirs[2], dirs[0], dirs[1]});
  EXPECT_TRUE(m.missing.empty());
  EXPECT_EQ(m.header.experiment, "toy");
  EXPECT_EQ(m.header.scenes, 10u);
  ASSERT_EQ(m.scenes.size(), whole.scenes.size());
  for (std::size_t k = 0; k < m.scenes.size(); ++k) {
    EXPECT_EQ(m.scenes[k].scene, k);
    EXPECT_EQ(m.scenes[k].records, whole.scenes[k].records);
  }
}

TEST_F(SceneRunnerTest, ResumeRunsOnlyTheScenesNotYetFinished) {
  const std::string dir = path("run");
  Toy interrupted;
  interrupted.fail_at = 6;
  EXPECT_THROW((void)run_scenes(interrupted.experiment(), {.results_dir = dir}), std::runtime_error);
  EXPECT_EQ(*interrupted.calls, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
  const Toy resumed;
  std::vector<std::size_t> progress;
  const SceneRun r = run_scenes(resumed.experiment(),
                                {.results_dir = dir, .progress = [&](std::size_t done, std::size_t total) {
                                   EXPECT_EQ(total, 10u);
                                   progress.push_back(done);
                                 }});
  EXPECT_EQ(*resumed.calls, (std::vector<std::size_t>{6, 7, 8, 9}));
  EXPECT_EQ(progress, (std::vector<std::size_t>{7, 8, 9, 10}));
  EXPECT_EQ(r.resumed, 6u);
  EXPECT_EQ(r.scenes.size(), 10u);
  EXPECT_EQ(r.scenes, run_scenes(Toy{}.experiment(), {}).scenes);
  const Toy done;
  EXPECT_EQ(run_scenes(done.experiment(), {.results_dir = dir}).resumed, 10u);
  EXPECT_TRUE(done.calls->empty());
}

TEST_F(SceneRunnerTest, OtherOptionsAreRefused) {
  const std::string dir = path("run");
  (void)run_scenes(Toy{}.experiment(), {.shard = {0, 2}, .results_dir = dir});
  Toy other;
  other.factor = 4;
  EXPECT_THAT(error_of([&] { (void)run_scenes(other.experiment(), {.shard = {0, 2}, .results_dir = dir}); }),
              HasSubstr("options.factor: 3 in " + dir + ", 4 in this run"));
  EXPECT_TRUE(other.calls->empty());
  // merging shards of different options names both folders and the field.
  const std::string dir2 = path("run2");
  (void)run_scenes(other.experiment(), {.shard = {1, 2}, .results_dir = dir2});
  EXPECT_THAT(error_of([&] { (void)merge_results(std::vector<std::string>{dir, dir2}); }),
              HasSubstr("options.factor: 3 in " + dir + ", 4 in " + dir2));
}

TEST_F(SceneRunnerTest, MergeReportsMissingAndDuplicatedScenes) {
  const Toy toy;
  const std::string a = path("a"), b = path("b"), c = path("c");
  (void)run_scenes(toy.experiment(), {.shard = {0, 3}, .results_dir = a});
  (void)run_scenes(toy.experiment(), {.shard = {1, 3}, .results_dir = b});
  const MergedResults m = merge_results(std::vector<std::string>{a, b});
  EXPECT_EQ(m.missing, (std::vector<std::size_t>{2, 5, 8}));
  EXPECT_EQ(m.scenes.size(), 7u);
  // a second run of shard 1 of 3 into another folder: its scenes are in two folders
  (void)run_scenes(toy.experiment(), {.shard = {1, 3}, .results_dir = c});
  const std::string e = error_of([&] { (void)merge_results(std::vector<std::string>{a, b, c}); });
  EXPECT_THAT(e, HasSubstr("3 scene(s) are in more than one folder: 1, 4, 7"));
  EXPECT_THAT(e, HasSubstr("scene 1 is in " + b + " and " + c));
  EXPECT_THAT(error_of([&] { (void)merge_results(std::vector<std::string>{a, a + "/"}); }), HasSubstr("given twice"));
  EXPECT_THAT(error_of([&] { (void)merge_results(std::vector<std::string>{}); }), HasSubstr("no results folders"));
  EXPECT_THAT(error_of([&] { (void)merge_results(std::vector<std::string>{path("none")}); }), HasSubstr("not a results folder"));
}

TEST_F(SceneRunnerTest, ShardsOfOneFolderRunOneAfterAnother) {
  // a folder may collect several shards in turn: each skips what it finds of its own.
  const std::string dir = path("run");
  (void)run_scenes(Toy{}.experiment(), {.shard = {0, 2}, .results_dir = dir});
  const Toy second;
  EXPECT_EQ(run_scenes(second.experiment(), {.shard = {1, 2}, .results_dir = dir}).resumed, 0u);
  EXPECT_EQ(second.calls->size(), 5u);
  EXPECT_TRUE(merge_results(std::vector<std::string>{dir}).missing.empty());
}

TEST(SceneRanges, CompressesRuns) {
  EXPECT_EQ(scene_ranges(std::vector<std::size_t>{0, 1, 2, 3, 4, 7, 9, 10, 11}), "0-4, 7, 9-11");
  EXPECT_EQ(scene_ranges(std::vector<std::size_t>{}), "");
  EXPECT_EQ(scene_ranges(std::vector<std::size_t>{1, 3, 5, 7}, 2), "1, 3 and 2 more");
}

}  // namespace
}  // namespace mog::experiments
