#include "mog/viz/replay_page.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/viz/svg.hpp"

namespace mog::viz {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

model::Scene default_scene() {
  return io::parse_scene(io::default_scene_text(), "default", io::builtin_library());
}

// a simulation result as the simulator reports it, without running MuJoCo.
physics::SimulationResult fake_result(const model::Scene& s, physics::Verdict verdict, std::vector<std::size_t> held) {
  physics::SimulationResult r;
  r.verdict = verdict;
  r.criterion = physics::SuccessCriterion::lift;
  r.held = std::move(held);
  r.final_gap_m = 0.030;
  r.h_fmin_m = 0.029;
  r.steps = 200;
  r.sim_time_s = 0.2;
  for (std::size_t k = 0; k < 3; ++k) {
    physics::Frame f;
    f.time_s = 0.01 * static_cast<double>(k);
    f.phase = k < 2 ? "close" : "lift";
    for (const model::SceneObject& o : s.objects()) f.poses.push_back(o.pose());
    f.heights_m.assign(s.size(), k < 2 ? 0.0 : 0.005);
    f.left_jaw_travel_m = 0.005 * static_cast<double>(k);
    f.right_jaw_travel_m = 0.004 * static_cast<double>(k);
    r.frames.push_back(f);
  }
  r.final_poses = r.frames.back().poses;
  return r;
}

Replay one_episode(const model::Scene& s, const physics::SimulationResult& r, std::span<const std::size_t> group) {
  Replay replay;
  replay.title = "t";
  replay.gripper = s.gripper();
  replay.objects = replay_objects(s);
  replay.fates = grasp_fates();
  replay.episodes.push_back(simulation_episode(s, {0.0, 0.0, 1.57}, group, r, "grasp"));
  return replay;
}

TEST(ReplayPage, FatesFollowTheGroupAndWhatWasHeld) {
  const model::Scene s = default_scene();
  const std::vector<std::size_t> group{0, 1};
  const ReplayEpisode ep = simulation_episode(s, {}, group, fake_result(s, physics::Verdict::failure, {0, 2}), "x");
  EXPECT_EQ(ep.fates, (std::vector<std::string>{"picked", "missed", "carried"}));
  const ReplayEpisode bad = simulation_episode(s, {}, group, fake_result(s, physics::Verdict::inconclusive, {}), "x");
  EXPECT_EQ(bad.fates, (std::vector<std::string>{"unknown", "unknown", "untouched"}));
  // the gap criterion does not lift: a success holds the group.
  physics::SimulationResult gap = fake_result(s, physics::Verdict::success, {});
  gap.criterion = physics::SuccessCriterion::gap;
  EXPECT_EQ(simulation_episode(s, {}, group, gap, "x").fates, (std::vector<std::string>{"picked", "picked", "untouched"}));
}

TEST(ReplayPage, EpisodeCarriesFramesOutcomeAndMetrics) {
  const model::Scene s = default_scene();
  const std::vector<std::size_t> group{0, 1, 2};
  const ReplayEpisode ep = simulation_episode(s, {0.01, 0.02, 0.3}, group, fake_result(s, physics::Verdict::success, {0, 1, 2}), "g");
  EXPECT_EQ(ep.outcome, "success");
  EXPECT_EQ(ep.frames.size(), 3u);
  EXPECT_EQ(ep.objects, (std::vector<std::size_t>{0, 1, 2}));
  ASSERT_FALSE(ep.metrics.empty());
  EXPECT_EQ(ep.metrics[0].name, "group objects picked");
  EXPECT_EQ(ep.metrics[0].value, 3.0);
}

TEST(ReplayPage, WithoutFramesShowsBeforeAndAfter) {
  const model::Scene s = default_scene();
  physics::SimulationResult r = fake_result(s, physics::Verdict::failure, {});
  r.frames.clear();
  r.final_poses[0].x += 0.01;
  const std::vector<std::size_t> group{0};
  const ReplayEpisode ep = simulation_episode(s, {}, group, r, "g");
  ASSERT_EQ(ep.frames.size(), 2u);
  EXPECT_EQ(ep.frames[0].poses[0].x, s.object(0).pose().x);
  EXPECT_EQ(ep.frames[1].poses[0].x, r.final_poses[0].x);
}

TEST(ReplayPage, BrokenSimulationKeepsOnlyFiniteFrames) {
  const model::Scene s = default_scene();
  physics::SimulationResult r = fake_result(s, physics::Verdict::inconclusive, {});
  r.frames[2].poses[1].x = std::numeric_limits<double>::quiet_NaN();
  r.final_gap_m = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::size_t> group{0, 1, 2};
  const Replay replay = one_episode(s, r, group);
  EXPECT_EQ(replay.episodes[0].frames.size(), 2u);
  EXPECT_NO_THROW(validate_replay(replay));
  EXPECT_THAT(render_replay_html(replay), HasSubstr("mog-replay"));
}

TEST(ReplayPage, DocumentHasTheDocumentedFields) {
  const model::Scene s = default_scene();
  const std::vector<std::size_t> group{0, 1, 2};
  const io::Json j = replay_to_json(one_episode(s, fake_result(s, physics::Verdict::success, {0, 1, 2}), group));
  EXPECT_EQ(j["format"], "mog-replay");
  EXPECT_EQ(j["version"], 2);
  for (const char* key : {"title", "speed", "gripper", "objects", "fates", "episodes"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("cell"));  // a grasp on a bare table
  EXPECT_EQ(j["speed"], 0.1);
  EXPECT_EQ(j["objects"].size(), 3u);
  EXPECT_EQ(j["objects"][0]["id"], "pentagon");
  const io::Json& ep = j["episodes"][0];
  for (const char* key : {"label", "grasp", "objects", "group", "fates", "outcome", "reason", "metrics", "poses", "heights",
                          "moving", "frames"}) {
    EXPECT_TRUE(ep.contains(key)) << key;
  }
  EXPECT_FALSE(ep.contains("observed"));
  const io::Json& f = ep["frames"][2];
  for (const char* key : {"time", "phase", "poses", "heights", "left_jaw_travel", "right_jaw_travel", "lift", "gripper_offset"}) {
    EXPECT_TRUE(f.contains(key)) << key;
  }
  EXPECT_EQ(ep["moving"], io::Json::array({0, 1, 2}));  // every object rises in the last frame
  EXPECT_EQ(f["poses"].size(), 3u);
  EXPECT_EQ(f["phase"], "lift");
  EXPECT_EQ(f["gripper_offset"], io::Json::array({0.0, 0.0}));
}

// frames hold only the objects that move, rounded to what the page can show.
TEST(ReplayPage, FramesHoldWhatMovesRounded) {
  const model::Scene s = default_scene();
  physics::SimulationResult r = fake_result(s, physics::Verdict::success, {1});
  for (physics::Frame& f : r.frames) {
    f.heights_m = {0.0, f.heights_m[1], 0.0};
    f.poses[1].x += 0.001 * f.time_s + 1.234567e-7;
    f.gripper_offset_m = {0.123456789, -0.0000049};
  }
  const std::vector<std::size_t> group{1};
  const io::Json j = replay_to_json(one_episode(s, r, group));
  const io::Json& ep = j["episodes"][0];
  EXPECT_EQ(ep["moving"], io::Json::array({1}));
  ASSERT_EQ(ep["poses"].size(), 3u);
  EXPECT_EQ(ep["poses"][0][0], 0.004);  // pentagon, as in the scene
  EXPECT_EQ(ep["poses"][0][2], 0.12);
  const io::Json& last = ep["frames"][2];
  ASSERT_EQ(last["poses"].size(), 1u);
  EXPECT_EQ(last["poses"][0][0], -0.00598);  // -0.006 + 0.02 mm, to 10 um
  EXPECT_EQ(last["heights"], io::Json::array({0.005}));
  EXPECT_EQ(last["gripper_offset"].dump(), "[0.12346,0.0]");
  EXPECT_EQ(last["time"], 0.02);
}

TEST(ReplayPage, TheCellAndTheSpeedAreData) {
  const model::Scene s = default_scene();
  const std::vector<std::size_t> group{0, 1, 2};
  Replay replay = one_episode(s, fake_result(s, physics::Verdict::success, {0, 1, 2}), group);
  replay.cell = physics::CellLayout{};
  replay.speed = 0.5;
  const io::Json j = replay_to_json(replay);
  EXPECT_EQ(j["speed"], 0.5);
  EXPECT_EQ(j["cell"]["table"]["size"], io::Json::array({0.7, 0.5}));
  EXPECT_EQ(j["cell"]["bin"]["center"], io::Json::array({0.45, 0.0}));
  replay.speed = 0.3;  // not one the page offers
  EXPECT_THROW(validate_replay(replay), std::invalid_argument);
  replay.speed = 1.0;
  replay.cell->bin.size_x_m = 0.0;
  EXPECT_THROW(validate_replay(replay), std::invalid_argument);
}

TEST(ReplayPage, AnAttemptsCameraFrameIsADataUrl) {
  const model::Scene s = default_scene();
  const std::vector<std::size_t> group{0, 1, 2};
  Replay replay = one_episode(s, fake_result(s, physics::Verdict::success, {0, 1, 2}), group);
  EXPECT_FALSE(replay_to_json(replay)["episodes"][0].contains("camera"));
  replay.episodes[0].camera_png = std::string("\x89PNG\r\n\x1a\n", 8);
  const io::Json j = replay_to_json(replay);
  EXPECT_EQ(j["episodes"][0]["camera"], "data:image/png;base64,iVBORw0KGgo=");
  EXPECT_EQ(base64("Man"), "TWFu");
  EXPECT_EQ(base64("Ma"), "TWE=");
  EXPECT_EQ(base64("M"), "TQ==");
  EXPECT_EQ(base64(""), "");
}

// a picking run: the table shrinks between attempts; every attempt is an episode.
TEST(ReplayPage, PickingRunFitsAsEpisodesOverAChangingTable) {
  const model::Scene s = default_scene();
  Replay run;
  run.gripper = s.gripper();
  run.objects = replay_objects(s);
  run.fates = grasp_fates();
  run.fates.push_back({"gone", "#000000", "picked before"});
  for (std::size_t attempt = 0; attempt < 3; ++attempt) {
    ReplayEpisode ep;
    ep.label = "attempt " + std::to_string(attempt + 1);
    for (std::size_t i = attempt; i < 3; ++i) ep.objects.push_back(i);  // one object fewer each time
    ep.group = {0};
    ep.fates.assign(ep.objects.size(), "untouched");
    ep.fates[0] = "picked";
    ep.outcome = "success";
    ReplayFrame f;
    for (const std::size_t i : ep.objects) f.poses.push_back(s.object(i).pose());
    ep.frames = {f, f};
    ep.metrics = {{"attempts", static_cast<double>(attempt + 1), ""}, {"picked", static_cast<double>(attempt + 1), ""},
                  {"success rate", 100.0, "%"}, {"PPH", 420.0, "/h"}};
    run.episodes.push_back(std::move(ep));
  }
  EXPECT_NO_THROW(validate_replay(run));
  const io::Json j = replay_to_json(run);
  EXPECT_EQ(j["episodes"].size(), 3u);
  EXPECT_EQ(j["episodes"][2]["objects"], io::Json::array({2}));
  EXPECT_EQ(j["episodes"][2]["poses"].size(), 1u);
  EXPECT_EQ(j["episodes"][2]["frames"][0]["poses"].size(), 0u);  // nothing moves
  EXPECT_EQ(j["episodes"][1]["metrics"][3]["name"], "PPH");
}

TEST(ReplayPage, InconsistentReplaysAreRefused) {
  const model::Scene s = default_scene();
  const std::vector<std::size_t> group{0, 1, 2};
  const Replay good = one_episode(s, fake_result(s, physics::Verdict::success, {0, 1, 2}), group);
  EXPECT_NO_THROW(validate_replay(good));
  Replay r = good;
  r.episodes.clear();
  EXPECT_THROW(validate_replay(r), std::invalid_argument);
  r = good;
  r.episodes[0].objects[0] = 7;
  EXPECT_THROW(validate_replay(r), std::invalid_argument);
  r = good;
  r.episodes[0].fates[0] = "vanished";
  EXPECT_THROW(validate_replay(r), std::invalid_argument);
  r = good;
  r.episodes[0].frames[1].poses.pop_back();
  EXPECT_THROW(validate_replay(r), std::invalid_argument);
  r = good;
  r.episodes[0].group.push_back(3);
  EXPECT_THROW(validate_replay(r), std::invalid_argument);
  r = good;
  r.episodes[0].outcome = "perhaps";
  EXPECT_THROW(validate_replay(r), std::invalid_argument);
  r = good;
  r.episodes[0].observed.assign(2, {});
  EXPECT_THROW(validate_replay(r), std::invalid_argument);
  r = good;
  r.episodes[0].frames[1].gripper_offset_m.x = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate_replay(r), std::invalid_argument);
  r = good;
  r.episodes[0].frames.clear();
  EXPECT_THROW(render_replay_html(r), std::invalid_argument);
}

TEST(ReplayPage, PageIsSelfContainedAndEscapesItsData) {
  const std::string text = R"({"objects": [{"id": "</script><b>x", "shape": "r_1", "pose": [0, 0, 0]}]})";
  const model::Scene s = io::parse_scene(text, "x", io::builtin_library());
  const std::vector<std::size_t> group{0};
  const std::string html = render_replay_html(one_episode(s, fake_result(s, physics::Verdict::success, {0}), group));
  EXPECT_THAT(html, HasSubstr("<!DOCTYPE html>"));
  EXPECT_THAT(html, Not(HasSubstr("MOG_REPLAY_DATA")));
  EXPECT_THAT(html, Not(HasSubstr("</script><b>")));  // the id cannot end the data element
  EXPECT_THAT(html, HasSubstr(R"(\u003c/script>\u003cb>x)"));
  // nothing to fetch: no URLs, no external scripts, styles or images.
  EXPECT_THAT(html, Not(HasSubstr("http://")));
  EXPECT_THAT(html, Not(HasSubstr("https://")));
  EXPECT_THAT(html, Not(HasSubstr("<script src")));
  EXPECT_THAT(html, Not(HasSubstr("<link")));
  EXPECT_THAT(html, Not(HasSubstr("<img")));
}

}  // namespace
}  // namespace mog::viz
