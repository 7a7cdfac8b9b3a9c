// A picking run as a replay page: fates of an attempt, one episode per attempt over the
// table before it, running metrics, frames thinned during the carry; and a run of the
// MuJoCo cell end to end.

#include "mog/viz/picking_replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"

namespace mog::viz {
namespace {

using ::testing::HasSubstr;

model::Scene default_scene() { return io::parse_scene(io::default_scene_text(), "default", io::builtin_library()); }

model::Scene without(const model::Scene& s, const std::vector<std::string>& gone) {
  std::vector<model::SceneObject> left;
  for (const model::SceneObject& o : s.objects()) {
    if (std::find(gone.begin(), gone.end(), o.id()) == gone.end()) left.push_back(o);
  }
  return model::Scene::make(std::move(left), s.gripper());
}

physics::Frame frame_of(const model::Scene& s, double t, const char* phase, geom::Vec2 offset = {}) {
  physics::Frame f;
  f.time_s = t;
  f.phase = phase;
  for (const model::SceneObject& o : s.objects()) f.poses.push_back(o.pose());
  f.heights_m.assign(s.size(), 0.0);
  f.gripper_offset_m = offset;
  return f;
}

// an attempt as the picking loop records it, without running MuJoCo.
pick::AttemptRecord attempt(std::size_t index, const model::Scene& table, std::vector<std::string> group,
                            physics::AttemptOutcome outcome, std::vector<std::string> picked) {
  pick::AttemptRecord a;
  a.index = index;
  a.group = std::move(group);
  a.grasp = {0.0, 0.0, 1.57};
  a.planning_time_s = 0.5;
  a.motion_time_s = 10.5;
  a.objects_before = table.size();
  a.objects_after = table.size() - picked.size();
  a.execution.outcome = outcome;
  a.execution.picked = std::move(picked);
  if (outcome != physics::AttemptOutcome::jaws_landed) {
    for (int k = 0; k < 5; ++k) a.execution.frames.push_back(frame_of(table, 0.01 * k, k < 3 ? "close" : "lift"));
  }
  a.table = table;
  a.observed = table;
  return a;
}

TEST(PickingReplay, FatesFollowWhatTheCellDid) {
  const model::Scene s = default_scene();  // pentagon, thin, rect
  pick::AttemptRecord a = attempt(1, s, {"pentagon", "thin"}, physics::AttemptOutcome::picked, {"pentagon"});
  a.execution.dropped = {"thin"};
  a.execution.moved = {"rect"};
  EXPECT_EQ(attempt_fates(s, a), (std::vector<std::string>{"picked", "dropped", "moved"}));
  a.execution.dropped.clear();
  a.execution.fell_off = {"thin"};
  a.execution.moved.clear();
  EXPECT_EQ(attempt_fates(s, a), (std::vector<std::string>{"picked", "fell_off", "untouched"}));
  // every fate is one the page knows
  const std::vector<ReplayFate> fates = picking_fates();
  for (const char* name : {"picked", "dropped", "fell_off", "moved", "untouched", "landed_on"}) {
    EXPECT_TRUE(std::any_of(fates.begin(), fates.end(), [&](const ReplayFate& f) { return f.name == name; })) << name;
  }
}

TEST(PickingReplay, AnAttemptSeenByTheRgbdCameraCarriesItsFrame) {
  const model::Scene s = default_scene();
  pick::PickingResult run;
  run.objects_total = s.size();
  run.attempts.push_back(attempt(1, s, {"pentagon"}, physics::AttemptOutcome::picked, {"pentagon"}));
  run.attempts.push_back(attempt(2, s, {"thin"}, physics::AttemptOutcome::missed, {}));
  run.attempts[0].overlay_png = {0x89, 'P', 'N', 'G'};
  const Replay replay = picking_replay(run, {});
  ASSERT_EQ(replay.episodes.size(), 2u);
  EXPECT_EQ(replay.episodes[0].camera_png, std::string("\x89PNG"));
  EXPECT_TRUE(replay.episodes[1].camera_png.empty());
}

TEST(PickingReplay, JawsThatLandShowTheOpenGripperOverTheObjectsUnderThem) {
  const model::Scene s = default_scene();
  // the closing axis along x through the middle object: both jaws come down on the row.
  pick::AttemptRecord a = attempt(1, s, {"thin"}, physics::AttemptOutcome::jaws_landed, {});
  a.grasp = {-0.006 + 0.0425, 0.004, 0.0};
  a.execution.reason = "the open jaws land on object thin";
  const std::vector<std::string> fates = attempt_fates(s, a);
  EXPECT_EQ(fates[1], "landed_on");
  pick::PickingResult run;
  run.objects_total = s.size();
  run.attempts.push_back(a);
  const Replay replay = picking_replay(run, {});
  ASSERT_EQ(replay.episodes.size(), 1u);
  const ReplayEpisode& ep = replay.episodes[0];
  // the open gripper comes down from the pre-grasp height until its jaws meet the object.
  ASSERT_GT(ep.frames.size(), 3u);
  ASSERT_TRUE(ep.approach_m);
  EXPECT_DOUBLE_EQ(*ep.approach_m, 0.10);
  EXPECT_DOUBLE_EQ(ep.retreat_m, 0.10);
  for (const ReplayFrame& f : ep.frames) {
    EXPECT_EQ(f.phase, "approach");
    EXPECT_EQ(f.left_jaw_travel_m, 0.0);
  }
  EXPECT_DOUBLE_EQ(ep.frames.front().lift_m, 0.10);
  const double top = s.object(*s.find("thin")).shape().height_m;
  EXPECT_NEAR(ep.frames.back().lift_m, top - ep.plate_bottom_m, 1e-12);
  for (std::size_t k = 1; k < ep.frames.size(); ++k) EXPECT_LT(ep.frames[k].lift_m, ep.frames[k - 1].lift_m);
  EXPECT_EQ(ep.outcome, "jaws_landed");
  EXPECT_EQ(ep.reason, "the open jaws land on object thin");
  EXPECT_NO_THROW(validate_replay(replay));
}

TEST(PickingReplay, AnEpisodePerAttemptOverTheTableBeforeIt) {
  const model::Scene s = default_scene();
  pick::PickingResult run;
  run.objects_total = 3;
  run.attempts.push_back(attempt(1, s, {"pentagon", "thin"}, physics::AttemptOutcome::picked, {"pentagon", "thin"}));
  const model::Scene after = without(s, {"pentagon", "thin"});
  run.attempts.push_back(attempt(2, after, {"rect"}, physics::AttemptOutcome::missed, {}));
  run.attempts.back().execution.reason = "nothing was lifted";
  run.attempts.push_back(attempt(3, after, {"rect"}, physics::AttemptOutcome::picked, {"rect"}));
  run.picked = {"pentagon", "thin", "rect"};
  PickingReplayOptions options;
  options.title = "a run";
  const Replay replay = picking_replay(run, physics::CellLayout{}, options);
  EXPECT_NO_THROW(validate_replay(replay));
  EXPECT_EQ(replay.title, "a run");
  ASSERT_TRUE(replay.cell.has_value());
  EXPECT_EQ(replay.cell->bin.center.x, 0.45);
  EXPECT_EQ(replay.speed, 0.5);
  ASSERT_EQ(replay.objects.size(), 3u);
  ASSERT_EQ(replay.episodes.size(), 3u);
  EXPECT_EQ(replay.episodes[0].objects, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(replay.episodes[0].group, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(replay.episodes[0].fates, (std::vector<std::string>{"picked", "picked", "untouched"}));
  EXPECT_EQ(replay.episodes[1].objects, (std::vector<std::size_t>{2}));  // rect, the same object
  EXPECT_EQ(replay.episodes[1].group, (std::vector<std::size_t>{0}));
  EXPECT_EQ(replay.episodes[1].outcome, "missed");
  EXPECT_EQ(replay.episodes[1].reason, "nothing was lifted");
  EXPECT_EQ(replay.episodes[0].label, "attempt 1");
  // the observation equals the truth: nothing to outline
  EXPECT_TRUE(replay.episodes[0].observed.empty());
  // running metrics: after attempt 2, 1 of 2 successful, 2 of 3 picked, in 2 x 11 s
  const auto value = [&](std::size_t e, const std::string& name) {
    for (const ReplayMetric& m : replay.episodes[e].metrics) {
      if (m.name == name) return m.value;
    }
    ADD_FAILURE() << "no metric " << name;
    return 0.0;
  };
  EXPECT_EQ(value(1, "attempts"), 2.0);
  EXPECT_EQ(value(1, "picked so far"), 2.0);
  EXPECT_DOUBLE_EQ(value(1, "success rate"), 50.0);
  EXPECT_DOUBLE_EQ(value(1, "PPH"), 3600.0 * 2.0 / 22.0);
  EXPECT_EQ(value(1, "objects left"), 1.0);
  EXPECT_EQ(value(0, "picked"), 2.0);
  EXPECT_EQ(value(1, "picked"), 0.0);
  EXPECT_EQ(value(0, "planned group"), 2.0);
  EXPECT_EQ(value(2, "picked so far"), 3.0);
  EXPECT_DOUBLE_EQ(value(2, "percent picked"), 100.0);
  EXPECT_DOUBLE_EQ(value(2, "success rate"), 200.0 / 3.0);
  // the last episode's metrics are the run's
  const pick::PickingMetrics m = pick::compute_metrics(run);
  EXPECT_DOUBLE_EQ(value(2, "PPH"), m.pph);
}

TEST(PickingReplay, TheCameraIsOutlinedWhereItSawOtherwise) {
  const model::Scene s = default_scene();
  pick::AttemptRecord a = attempt(1, s, {"thin"}, physics::AttemptOutcome::missed, {});
  std::vector<model::SceneObject> seen(s.objects().begin(), s.objects().end());
  seen[0] = model::SceneObject("pentagon", seen[0].shape(), {seen[0].pose().x - 0.003, seen[0].pose().y, seen[0].pose().theta});
  a.observed = model::Scene::make(seen, s.gripper());
  pick::PickingResult run;
  run.objects_total = 3;
  run.attempts.push_back(a);
  const Replay replay = picking_replay(run, {});
  ASSERT_EQ(replay.episodes[0].observed.size(), 3u);
  EXPECT_DOUBLE_EQ(replay.episodes[0].observed[0].x, s.object(0).pose().x - 0.003);
  EXPECT_EQ(replay.episodes[0].observed[1].x, s.object(1).pose().x);
}

TEST(PickingReplay, CarryFramesAreThinnedTheGraspIsNot) {
  const model::Scene s = default_scene();
  std::vector<ReplayFrame> frames;
  const char* phases[] = {"close", "lift", "carry", "settle"};
  for (int k = 0; k < 400; ++k) {
    ReplayFrame f;
    f.time_s = 0.01 * k;
    f.phase = phases[k / 100];
    f.poses.assign(s.size(), {});
    frames.push_back(f);
  }
  const std::vector<ReplayFrame> kept = thin_carry_frames(frames, 0.04);
  const auto count = [&](const char* phase) {
    return std::count_if(kept.begin(), kept.end(), [&](const ReplayFrame& f) { return f.phase == phase; });
  };
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const std::string& p = kept[k].phase;
    if (k > 0 && p == kept[k - 1].phase && (p == "carry" || p == "settle") && k + 1 < kept.size()) {
      EXPECT_GE(kept[k].time_s - kept[k - 1].time_s, 0.04 - 1e-9);
    }
  }
  EXPECT_EQ(count("close"), 100);
  EXPECT_EQ(count("lift"), 100);
  EXPECT_EQ(count("carry"), 25);   // 2.00 s to 2.99 s, every 40 ms
  EXPECT_EQ(count("settle"), 26);  // and the last frame
  EXPECT_EQ(kept.front().time_s, 0.0);
  EXPECT_EQ(kept.back().time_s, frames.back().time_s);
  EXPECT_EQ(thin_carry_frames(frames, 0.0).size(), frames.size());
}

TEST(PickingReplay, AnUnrecordedRunIsRefused) {
  const model::Scene s = default_scene();
  pick::PickingResult run;
  EXPECT_THROW(picking_replay(run, {}), std::invalid_argument);
  run.attempts.push_back(attempt(1, s, {"thin"}, physics::AttemptOutcome::missed, {}));
  run.attempts.back().table.reset();
  EXPECT_THROW(picking_replay(run, {}), std::invalid_argument);
}

// the MuJoCo cell clears the default scene: the recorded frames carry the load to the bin,
// the page holds the cell and stays small.
TEST(PickingReplay, ARecordedRunOfTheCell) {
  const model::Scene s = default_scene();
  const physics::CellOptions cell_options = physics::default_cell_options();
  const auto cell = physics::make_mujoco_cell(s, cell_options);
  pick::PickingOptions options;
  options.record = true;
  options.max_attempts = 3;
  const pick::PickingResult run = pick::run_picking(*cell, options);
  ASSERT_FALSE(run.attempts.empty());
  const pick::AttemptRecord& first = run.attempts.front();
  ASSERT_EQ(first.execution.outcome, physics::AttemptOutcome::picked) << first.execution.reason;
  const Replay replay = picking_replay(run, cell_options.layout);
  const ReplayEpisode& ep = replay.episodes.front();
  // it begins with the descent from the pre-grasp height, then closes, lifts and carries
  EXPECT_EQ(ep.frames.front().phase, "approach");
  EXPECT_DOUBLE_EQ(ep.frames.front().lift_m, 0.10);
  const auto closing_starts = std::find_if(ep.frames.begin(), ep.frames.end(), [](const ReplayFrame& f) { return f.phase == "close"; });
  ASSERT_NE(closing_starts, ep.frames.end());
  EXPECT_EQ(std::prev(closing_starts)->lift_m, 0.0);
  EXPECT_GT(closing_starts->time_s, 0.4);  // 0.1 m at the arm's limits: 0.54 s
  // the carry ends over the bin
  const ReplayFrame& last = ep.frames.back();
  const geom::Vec2 to_bin = cell_options.layout.bin.center - geom::Vec2{first.grasp.x, first.grasp.y};
  EXPECT_NEAR(last.gripper_offset_m.x, to_bin.x, 1e-3);
  EXPECT_NEAR(last.gripper_offset_m.y, to_bin.y, 1e-3);
  EXPECT_NEAR(last.lift_m, cell_options.lift_height_m, 2e-3);
  for (std::size_t i = 0; i < ep.objects.size(); ++i) {
    if (ep.fates[i] != "picked") continue;
    EXPECT_TRUE(cell_options.layout.bin.contains({last.poses[i].x, last.poses[i].y})) << replay.objects[ep.objects[i]].id;
  }
  // fewer frames than recorded, every one of the closing kept
  EXPECT_LT(ep.frames.size(), first.execution.frames.size());
  const auto closing = std::count_if(first.execution.frames.begin(), first.execution.frames.end(),
                                     [](const physics::Frame& f) { return f.phase == "close"; });
  const auto kept_closing =
      std::count_if(ep.frames.begin(), ep.frames.end(), [](const ReplayFrame& f) { return f.phase == "close"; });
  EXPECT_EQ(kept_closing, closing);
  const std::string html = render_replay_html(replay);
  EXPECT_THAT(html, HasSubstr("\"cell\""));
  EXPECT_LT(html.size(), 200000u) << "a 3-object attempt";
}

}  // namespace
}  // namespace mog::viz
