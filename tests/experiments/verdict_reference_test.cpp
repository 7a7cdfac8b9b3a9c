// The reference set of physics verdicts: its file format, its comparison, and the
// committed set (tests/data/verdicts.jsonl) replayed on a fixed subset, so a change that
// moves verdicts is caught (docs/physics.md, "The reference set of verdicts").

#include "mog/experiments/verdict_reference.hpp"

#include <map>
#include <set>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/file_io.hpp"
#include "mog/io/library_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::experiments {
namespace {

using ::testing::HasSubstr;

const char* const kCommittedSet = MOG_TEST_DATA_DIR "/verdicts.jsonl";

VerdictReference committed() {
  return parse_verdict_reference(io::read_text_file(kCommittedSet), kCommittedSet, io::builtin_library());
}

// the committed set re-simulated on every 10th scene of each object count: the same
// verdicts as recorded on at least 99.5 % of them.
TEST(VerdictReference, CommittedSubsetReplaysWithTheRecordedVerdicts) {
  const VerdictReference ref = committed();
  const std::vector<std::size_t> subset = verdict_subset(ref, 10);
  ASSERT_GE(subset.size(), 200u);
  const std::vector<CheckOutcome> now = replay_verdicts(ref, subset, physics::PhysicsOptions{}, 2);
  const VerdictComparison c = compare_verdicts(ref, subset, now);
  std::ostringstream diffs;
  for (const VerdictDifference& d : c.differences) {
    const ReferenceCheck& k = ref.checks[d.check];
    diffs << "check " << d.check << " (" << k.objects << " objects, scene " << k.scene << ", " << to_string(k.pick)
          << "): " << physics::to_string(k.recorded.verdict) << "/" << to_string(k.recorded.outcome) << " -> "
          << physics::to_string(d.now.verdict) << "/" << to_string(d.now.outcome) << " " << d.now.reason << "\n";
  }
  EXPECT_GE(c.agreement(), 0.995) << diffs.str();
  EXPECT_EQ(c.checks, subset.size());
  ASSERT_EQ(c.by_objects.size(), 6u);
}

// the committed set is large and varied enough to be a reference: at least 2000 checks,
// every object count, successes and each kind of failure.
TEST(VerdictReference, CommittedSetCoversEveryOutcome) {
  const VerdictReference ref = committed();
  EXPECT_GE(ref.checks.size(), 2000u);
  std::set<std::size_t> counts;
  std::map<OutcomeClass, std::size_t> classes;
  std::map<CheckPick, std::size_t> picks;
  for (const ReferenceCheck& c : ref.checks) {
    counts.insert(c.objects);
    ++classes[c.recorded.outcome];
    ++picks[c.pick];
  }
  EXPECT_EQ(counts, (std::set<std::size_t>{2, 3, 4, 5, 6, 7}));
  EXPECT_GE(classes[OutcomeClass::success], 500u);
  for (const OutcomeClass k : {OutcomeClass::escaped, OutcomeClass::not_in_line, OutcomeClass::not_lifted,
                               OutcomeClass::jaws_land}) {
    EXPECT_GE(classes[k], 20u) << to_string(k);
  }
  EXPECT_GT(picks[CheckPick::admissible], ref.checks.size() / 2);
}

TEST(VerdictReference, RecordWriteParseAndReplayAreIdentical) {
  VerdictReferenceOptions o;
  o.run.object_counts = {3};
  o.run.combinations = 1;
  o.run.scenes_per_combination = 1;
  o.admissible_per_scene = 2;
  const VerdictReference ref = record_verdict_reference(o, io::builtin_library());
  ASSERT_EQ(ref.scenes.size(), 1u);
  ASSERT_GE(ref.checks.size(), 4u);
  EXPECT_EQ(ref.checks.front().pick, CheckPick::admissible);
  const std::string text = verdict_reference_to_jsonl(ref);
  const VerdictReference back = parse_verdict_reference(text, "mem.jsonl", io::builtin_library());
  EXPECT_EQ(verdict_reference_to_jsonl(back), text);
  ASSERT_EQ(back.checks.size(), ref.checks.size());
  for (std::size_t i = 0; i < ref.checks.size(); ++i) {
    EXPECT_EQ(back.checks[i].grasp, ref.checks[i].grasp);  // bit-exact through the text
    EXPECT_EQ(back.checks[i].group, ref.checks[i].group);
  }
  // the simulator is deterministic: a replay agrees on everything, to the gap's rounding.
  const std::vector<std::size_t> all = verdict_subset(back, 1);
  const VerdictComparison c = compare_verdicts(back, all, replay_verdicts(back, all, {}, 2));
  EXPECT_EQ(c.verdict_agree, c.checks);
  EXPECT_TRUE(c.differences.empty());
  EXPECT_EQ(c.gap_differs_over_0_1mm, 0u);
  EXPECT_LE(c.max_gap_difference_m, 1e-7 + 1e-12);
}

TEST(VerdictReference, ComparisonCountsDisagreements) {
  VerdictReference ref = committed();
  const std::vector<std::size_t> some{0, 1, 2, 3};
  std::vector<CheckOutcome> now;
  for (const std::size_t i : some) now.push_back(ref.checks[i].recorded);
  const physics::Verdict was = now[1].verdict;
  now[1].verdict = was == physics::Verdict::success ? physics::Verdict::failure : physics::Verdict::success;
  now[2].held.push_back(99);
  const VerdictComparison c = compare_verdicts(ref, some, now);
  EXPECT_EQ(c.checks, 4u);
  EXPECT_EQ(c.verdict_agree, 3u);
  EXPECT_DOUBLE_EQ(c.agreement(), 0.75);
  EXPECT_EQ(c.held_agree, 3u);
  ASSERT_EQ(c.differences.size(), 2u);
  EXPECT_EQ(c.differences[0].check, 1u);
  EXPECT_TRUE(c.differences[0].verdict_differs);
  EXPECT_TRUE(c.differences[1].held_differs);
  EXPECT_FALSE(c.differences[1].verdict_differs);
  std::size_t total = 0;
  for (const auto& row : c.confusion) {
    for (const std::size_t n : row) total += n;
  }
  EXPECT_EQ(total, 4u);
  const io::Json j = verdict_comparison_to_json(ref, c);
  EXPECT_EQ(j["differences"].size(), 2u);
  EXPECT_EQ(j["agreement"], 0.75);
}

TEST(VerdictReference, ClassesFollowTheFailureKinds) {
  using physics::Failure;
  using physics::FailureKind;
  physics::SimulationResult r;
  r.verdict = physics::Verdict::failure;
  // the class is the kind's, whatever the words say.
  const auto cls = [&](FailureKind kind, std::string words = "unrelated words") {
    r.set_failure(Failure::of(kind, "a"));
    r.reason = std::move(words);
    return classify_outcome(r);
  };
  EXPECT_EQ(cls(FailureKind::escaped), OutcomeClass::escaped);
  EXPECT_EQ(cls(FailureKind::not_in_line), OutcomeClass::not_in_line);
  EXPECT_EQ(cls(FailureKind::gap_too_small), OutcomeClass::not_in_line);
  EXPECT_EQ(cls(FailureKind::not_lifted), OutcomeClass::not_lifted);
  EXPECT_EQ(cls(FailureKind::jaws_land), OutcomeClass::jaws_land);
  EXPECT_EQ(cls(FailureKind::out_of_reach), OutcomeClass::out_of_reach);
  EXPECT_EQ(cls(FailureKind::unspecified, "object a escaped the jaws"), OutcomeClass::other);
  r.verdict = physics::Verdict::inconclusive;
  EXPECT_EQ(cls(FailureKind::broken), OutcomeClass::inconclusive);
  r.verdict = physics::Verdict::success;
  EXPECT_EQ(cls(FailureKind::none), OutcomeClass::success);
  for (const OutcomeClass k : {OutcomeClass::success, OutcomeClass::not_in_line, OutcomeClass::other}) {
    EXPECT_EQ(parse_outcome_class(to_string(k)), k);
  }
  EXPECT_EQ(parse_check_pick("subgroup"), CheckPick::subgroup);
  EXPECT_FALSE(parse_check_pick("best"));
}

// a file's first lines with one line replaced; parsing must fail naming line and field.
std::string error_of(const std::string& text) {
  try {
    (void)parse_verdict_reference(text, "v.jsonl", io::builtin_library());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(VerdictReference, BadFilesAreRejectedWithLineFieldAndValue) {
  VerdictReferenceOptions o;
  o.run.object_counts = {3};
  o.run.combinations = 1;
  o.run.scenes_per_combination = 1;
  o.admissible_per_scene = 1;
  o.admissible_spread_per_scene = 0;
  o.area_per_scene = 1;
  o.diameter_per_scene = 0;
  o.subgroup_per_scene = 0;
  o.colliding_per_scene = 0;
  const std::string good = verdict_reference_to_jsonl(record_verdict_reference(o, io::builtin_library()));
  std::vector<std::string> lines;
  std::istringstream in(good);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 4u);  // header, scene, two checks
  const auto with = [&](std::size_t k, const std::string& from, const std::string& to) {
    std::string text;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      std::string l = lines[i];
      if (i == k) {
        const std::size_t p = l.find(from);
        EXPECT_NE(p, std::string::npos) << from;
        if (p != std::string::npos) l.replace(p, from.size(), to);
      }
      text += l + "\n";
    }
    return text;
  };
  EXPECT_THAT(error_of(""), HasSubstr("v.jsonl: is empty"));
  EXPECT_THAT(error_of(with(2, "\"verdict\":\"", "\"verdict\":\"maybe")), HasSubstr("v.jsonl: line 3.verdict: unknown verdict"));
  EXPECT_THAT(error_of(with(2, "\"pick\":", "\"colour\":1,\"pick\":")), HasSubstr("line 3.colour: unknown field"));
  EXPECT_THAT(error_of(with(3, "\"group\":[0,1,2]", "\"group\":[0,1,7]")), HasSubstr("line 4.group[2]: must be below 3, got 7"));
  EXPECT_THAT(error_of(with(3, "\"check\":[3,0]", "\"check\":[3,5]")), HasSubstr("line 4.check: names a scene"));
  EXPECT_THAT(error_of(with(3, "\"grasp\":[", "\"grasp\":[\"x\",")), HasSubstr("line 4.grasp"));
  EXPECT_THAT(error_of(with(1, "\"pose\":[", "\"pose\":[1e9,")), HasSubstr("line 2.document.objects[0].pose"));
  EXPECT_THAT(error_of(with(0, "\"mog_verdicts\":1", "\"mog_verdicts\":2")), HasSubstr("line 1.mog_verdicts: must be 1"));
  EXPECT_THAT(error_of(with(2, "{", "{{")), HasSubstr("line 3: invalid JSON at column"));
  EXPECT_THAT(error_of(lines[0] + "\n" + lines[1] + "\n" + lines[2] + "\n"), HasSubstr("truncated"));
}

}  // namespace
}  // namespace mog::experiments
