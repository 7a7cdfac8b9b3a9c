// mog experiment with --shard, --results and merge: shards merge to the unsharded run,
// resume skips finished scenes, and a run SIGKILLed mid-run again and again, then resumed
// until done, gives the uninterrupted run's results and never leaves a corrupt record.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "run_mog.hpp"
#include "mog/io/timing_json.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/json_lines.hpp"
#include "mog/io/json_read.hpp"
#include "mog/io/results_folder.hpp"
#include "temp_folder.hpp"

extern char** environ;

namespace mog::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;

using mog::test::mog;
using mog::test::Outcome;

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// gp alone plans in a few milliseconds per scene.
const std::vector<std::string> kPlanning{"experiment", "planning", "--objects", "3,6", "--combinations", "1",
                                         "--scenes", "3", "--methods", "gp", "--quiet"};


// each line without its last field (the planning CSV's planning_time_s).
std::string without_last_column(const std::string& csv) {
  std::istringstream lines(csv);
  std::string line, out;
  while (std::getline(lines, line)) out += line.substr(0, line.rfind(',')) + '\n';
  return out;
}

using ExperimentCli = mog::test::TempFolderTest;

TEST_F(ExperimentCli, TwoShardsMergeToTheUnshardedRun) {
  const Outcome whole = mog(kPlanning + std::vector<std::string>{"--out", path("whole.json"), "--csv", path("whole.csv")});
  ASSERT_EQ(whole.code, 0) << whole.err;
  for (const char* i : {"0", "1"}) {
    const Outcome shard = mog(kPlanning + std::vector<std::string>{"--shard", std::string(i) + "/2", "--results", path(std::string("s") + i)});
    ASSERT_EQ(shard.code, 0) << shard.err;
    const io::Json status = io::Json::parse(shard.out);
    EXPECT_EQ(status["shard"], std::string(i) + "/2");
    EXPECT_EQ(status["scenes"], 3);  // 6 scenes dealt out in turn
    EXPECT_EQ(status["run"], 3);
  }
  const Outcome merged = mog({"experiment", "merge", path("s1"), path("s0"), "--out", path("merged.json"), "--csv",
                              path("merged.csv"), "--plot", path("merged.svg")});
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(io::without_timing(io::Json::parse(merged.out)), io::without_timing(io::Json::parse(whole.out)));
  const io::Json a = io::Json::parse(io::read_text_file(path("whole.json")));
  const io::Json b = io::Json::parse(io::read_text_file(path("merged.json")));
  EXPECT_EQ(b["records"].size(), 6u);
  EXPECT_EQ(io::without_timing(b), io::without_timing(a));
  EXPECT_EQ(without_last_column(io::read_text_file(path("merged.csv"))), without_last_column(io::read_text_file(path("whole.csv"))));
  EXPECT_TRUE(fs::exists(path("merged.svg")));
}

TEST_F(ExperimentCli, ResumeSkipsFinishedScenesAndRefusesOtherOptions) {
  const std::string dir = path("r");
  const Outcome first = mog(kPlanning + std::vector<std::string>{"--shard", "1/3", "--results", dir});
  ASSERT_EQ(first.code, 0) << first.err;
  const Outcome again = mog(kPlanning + std::vector<std::string>{"--shard", "1/3", "--results", dir});
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(io::Json::parse(again.out)["resumed"], 2);
  EXPECT_EQ(io::Json::parse(again.out)["run"], 0);
  const Outcome other = mog(kPlanning + std::vector<std::string>{"--seed", "5", "--shard", "1/3", "--results", dir});
  EXPECT_EQ(other.code, 2);
  EXPECT_THAT(other.err, HasSubstr("options.seed: 2022 in " + dir + ", 5 in this run"));
  const Outcome criterion = mog(kPlanning + std::vector<std::string>{"--criterion", "gap", "--results", dir});
  EXPECT_EQ(criterion.code, 2);
  EXPECT_THAT(criterion.err, HasSubstr("options.physics.criterion: \"lift\" in"));
  // the whole run into the same folder resumes shard 1's scenes and runs the rest.
  const Outcome rest = mog(kPlanning + std::vector<std::string>{"--results", dir, "--threads", "2"});
  ASSERT_EQ(rest.code, 0) << rest.err;
  EXPECT_EQ(io::read_json_lines(dir + "/records.jsonl").values.size(), 6u);
}

TEST_F(ExperimentCli, MergeReportsMissingScenesAndRefusesMixedRuns) {
  ASSERT_EQ(mog(kPlanning + std::vector<std::string>{"--shard", "0/3", "--results", path("a")}).code, 0);
  ASSERT_EQ(mog(kPlanning + std::vector<std::string>{"--shard", "1/3", "--results", path("b")}).code, 0);
  const Outcome missing = mog({"experiment", "merge", path("a"), path("b"), "--out", path("m.json")});
  EXPECT_EQ(missing.code, 2);
  EXPECT_THAT(missing.err, HasSubstr("2 of the 6 scenes are in no folder: 2, 5"));
  EXPECT_FALSE(fs::exists(path("m.json")));
  const Outcome partial = mog({"experiment", "merge", path("a"), path("b"), "--partial"});
  ASSERT_EQ(partial.code, 0) << partial.err;
  EXPECT_EQ(io::Json::parse(partial.out)["methods"][0]["plans"], 4);
  EXPECT_THAT(partial.err, HasSubstr("left out"));
  ASSERT_EQ(mog(kPlanning + std::vector<std::string>{"--seed", "3", "--shard", "2/3", "--results", path("c")}).code, 0);
  const Outcome mixed = mog({"experiment", "merge", path("a"), path("b"), path("c")});
  EXPECT_EQ(mixed.code, 2);
  EXPECT_THAT(mixed.err, HasSubstr("options.seed: 2022 in " + path("a") + ", 3 in " + path("c")));
  const Outcome twice = mog({"experiment", "merge", path("a"), path("b"), path("b")});
  EXPECT_EQ(twice.code, 2);
  EXPECT_THAT(twice.err, HasSubstr("given twice"));
  // an experiment this mog does not know
  io::write_file_atomic(path("a") + "/experiment.json",
                        R"({"format": "mog results 1", "experiment": "juggling", "scenes": 6, "options": {}})");
  const Outcome unknown = mog({"experiment", "merge", path("a"), "--partial"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("unknown experiment \"juggling\""));
}

// ---- kill and resume, with the real binary ----

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<std::string> all{MOG_CLI_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// waits up to `limit` for the child; its exit status, or -1 if still running.
int wait_for(pid_t pid, Clock::duration limit) {
  const Clock::time_point until = Clock::now() + limit;
  for (;;) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    if (Clock::now() >= until) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

std::uintmax_t size_of(const std::string& file) {
  std::error_code ec;
  const std::uintmax_t n = fs::file_size(file, ec);
  return ec ? 0 : n;
}

// waits until the child has written past `bytes` of `file` (it has begun to record a
// scene) or has ended; its exit status, or -1 if it is still running.
int wait_for_growth(pid_t pid, const std::string& file, std::uintmax_t bytes) {
  for (;;) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    if (size_of(file) > bytes) return -1;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

// The kills come at moments the run's own progress defines, not a clock, so the test is
// the same on a fast machine and a loaded one: the first run is killed as soon as it is
// started (before any record), each of the next four the moment it starts writing a
// record past those it resumed (a kill in the middle of the run, at most one write
// apart from a torn line), then a run goes to the end.
TEST_F(ExperimentCli, KilledMidRunThenResumedGivesTheUninterruptedRun) {
  const std::vector<std::string> args{"experiment", "conditions", "--objects", "2,5", "--combinations", "1",
                                      "--scenes", "3", "--quiet"};
  const pid_t ref = spawn(args + std::vector<std::string>{"--out", path("reference.json")});
  ASSERT_GT(ref, 0);
  const int ref_status = wait_for(ref, std::chrono::minutes(5));
  ASSERT_TRUE(WIFEXITED(ref_status) && WEXITSTATUS(ref_status) == 0);

  const std::string dir = path("results");
  const std::string records = dir + "/records.jsonl";
  constexpr std::size_t kKills = 5;
  std::size_t kills = 0, mid_run_kills = 0, torn = 0, recorded = 0;
  for (std::size_t attempt = 0;; ++attempt) {
    ASSERT_LT(attempt, 20u) << "no run finished";
    // the bytes of the records already complete: a resumed run cuts a torn line off.
    const std::uintmax_t complete = io::read_json_lines(records).complete_bytes;
    const pid_t pid = spawn(args + std::vector<std::string>{"--results", dir, "--out", path("resumed.json")});
    ASSERT_GT(pid, 0);
    const int status = attempt == 0       ? -1
                       : attempt < kKills ? wait_for_growth(pid, records, complete)
                                          : wait_for(pid, std::chrono::minutes(5));
    if (status != -1) {
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
      // only the last run may end by itself: each one before records at least a scene.
      EXPECT_EQ(attempt, kKills) << "a run ended before its kill";
      break;
    }
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int killed = 0;
    ASSERT_EQ(::waitpid(pid, &killed, 0), pid);
    ++kills;
    // every complete line is a valid record (read_results_folder checks each), and the
    // kill lost at most the scene in flight: nothing recorded before disappears.
    const io::JsonLines lines = io::read_json_lines(records);
    torn += lines.torn_bytes > 0 ? 1 : 0;
    if (fs::exists(dir + "/experiment.json")) {
      EXPECT_NO_THROW((void)io::read_results_folder(dir));
    }
    EXPECT_GE(lines.values.size(), recorded);
    recorded = lines.values.size();
    mid_run_kills += recorded > 0 && recorded < 6 ? 1 : 0;
  }
  std::cout << "[ killed " << kills << " times, " << mid_run_kills << " with some scenes recorded (" << torn
            << " torn last lines) ]\n";
  EXPECT_EQ(kills, kKills);
  EXPECT_GE(mid_run_kills, 1u);
  EXPECT_EQ(io::read_json_lines(records).values.size(), 6u);
  EXPECT_EQ(io::parse_json(io::read_text_file(path("resumed.json")), "resumed.json"),
            io::parse_json(io::read_text_file(path("reference.json")), "reference.json"));
}

}  // namespace
}  // namespace mog::cli
