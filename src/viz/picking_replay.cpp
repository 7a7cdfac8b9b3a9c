#include "mog/viz/picking_replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mog/grasp/conditions.hpp"
#include "mog/grasp/grasp.hpp"
#include "mog/model/scene.hpp"

namespace mog::viz {

namespace {

bool has(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

bool thinned_phase(const std::string& phase) { return phase == "carry" || phase == "settle"; }

// an observation worth drawing: some object seen more than 0.1 mm or 0.1 degree from where
// it is (an exact camera's resolution moves touching objects by micrometres).
bool differs(const model::Scene& truth, const model::Scene& seen) {
  for (const model::SceneObject& o : seen.objects()) {
    const auto i = truth.find(o.id());
    if (!i) return true;
    const geom::Pose2& p = truth.object(*i).pose();
    if (std::hypot(p.x - o.pose().x, p.y - o.pose().y) > 1e-4 ||
        std::abs(model::wrap_angle(p.theta - o.pose().theta)) > 1.7453292519943295e-3) {
      return true;
    }
  }
  return false;
}

// the run's metrics after its first `count` attempts, by the definitions of compute_metrics.
std::vector<ReplayMetric> running_metrics(const pick::PickingResult& run, std::size_t count) {
  pick::PickingResult so_far;
  so_far.mode = run.mode;
  so_far.objects_total = run.objects_total;
  for (std::size_t k = 0; k < count; ++k) {
    const pick::AttemptRecord& a = run.attempts[k];
    pick::AttemptRecord light;  // what the metrics read, without the frames and tables
    light.execution.outcome = a.execution.outcome;
    light.push = a.push;
    light.planning_time_s = a.planning_time_s;
    light.motion_time_s = a.motion_time_s;
    so_far.attempts.push_back(std::move(light));
    so_far.picked.insert(so_far.picked.end(), a.execution.picked.begin(), a.execution.picked.end());
  }
  const pick::PickingMetrics m = pick::compute_metrics(so_far);
  const pick::AttemptRecord& a = run.attempts[count - 1];
  std::vector<ReplayMetric> metrics{
      {"picked", static_cast<double>(a.execution.picked.size()), a.execution.picked.size() == 1 ? "object" : "objects"},
      {"planned group", static_cast<double>(a.group.size()), a.group.size() == 1 ? "object" : "objects"},
      {"attempts", static_cast<double>(m.attempts), ""},
      {"picked so far", static_cast<double>(m.objects_picked), "of " + std::to_string(m.objects_total)},
      {"success rate", m.success_rate_percent, "%"},
      {"percent picked", m.picked_percent, "%"},
      {"PPH", m.pph, "/h"},
      {"objects left", static_cast<double>(a.objects_after), ""},
      {"planning time", a.planning_time_s, "s"},
      {"simulated objects", static_cast<double>(a.execution.simulated_objects), ""},
  };
  // a run that may push counts its pushes apart from the grasp attempts.
  if (run.mode == pick::PickMode::multi_push) metrics.insert(metrics.begin() + 3, {"pushes", static_cast<double>(m.pushes), ""});
  return metrics;
}

}  // namespace

std::vector<ReplayFate> picking_fates() {
  return {
      {"picked", "#22c55e", "into the bin"},
      {"dropped", "#f97316", "lifted, fell back onto the table"},
      {"fell_off", "#dc2626", "left the table: lost"},
      {"moved", "#facc15", "pushed on the table by more than 1 mm or 1 degree"},
      {"untouched", "#cbd5e1", "left where it lay"},
      {"landed_on", "#a855f7", "an open jaw came down on it: the attempt stopped"},
  };
}

std::vector<std::string> attempt_fates(const model::Scene& table, const pick::AttemptRecord& a) {
  const physics::Execution& e = a.execution;
  std::vector<std::size_t> landed_on;
  if (e.outcome == physics::AttemptOutcome::jaws_landed && table.size() > 0) {
    // the cell stops at the collision check of the open jaws; every object under them.
    const grasp::Grasp g = a.push ? physics::push_start_pose(*a.push) : a.grasp;
    landed_on = grasp::GraspEvaluator(table, {0}).colliding_objects(g);
  }
  std::vector<std::string> fates;
  fates.reserve(table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    const std::string& id = table.object(i).id();
    if (has(e.picked, id)) {
      fates.emplace_back("picked");
    } else if (has(e.fell_off, id)) {
      fates.emplace_back("fell_off");
    } else if (has(e.dropped, id)) {
      fates.emplace_back("dropped");
    } else if (has(e.moved, id)) {
      fates.emplace_back("moved");
    } else if (std::find(landed_on.begin(), landed_on.end(), i) != landed_on.end()) {
      fates.emplace_back("landed_on");
    } else {
      fates.emplace_back("untouched");
    }
  }
  return fates;
}

std::pair<std::vector<ReplayFrame>, double> approach_frames(const model::Scene& table, double from_m, double to_m,
                                                            const PickingReplayOptions& o) {
  const double d = std::max(0.0, from_m - to_m);
  // a minimum-jerk move of d peaks at 1.875 d / T in speed and 5.77 d / T^2 in acceleration.
  const double duration = d <= 0.0 ? 0.0 : std::max(1.875 * d / o.arm_speed_mps, std::sqrt(5.7735026919 * d / o.arm_acceleration_mps2));
  const double interval = o.carry_frame_interval_s > 0.0 ? o.carry_frame_interval_s : 0.01;
  const auto steps = static_cast<std::size_t>(std::ceil(duration / interval - 1e-9));
  std::vector<ReplayFrame> frames;
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = steps == 0 ? 0.0 : duration * static_cast<double>(k) / static_cast<double>(steps);
    const double tau = duration > 0.0 ? t / duration : 1.0;
    ReplayFrame f = still_frame(table, "approach");
    f.time_s = t;
    f.lift_m = from_m - d * tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
    frames.push_back(std::move(f));
  }
  return {std::move(frames), duration};
}

std::vector<ReplayFrame> thin_carry_frames(std::vector<ReplayFrame> frames, double carry_interval_s) {
  if (carry_interval_s <= 0.0 || frames.size() < 3) return frames;
  std::vector<ReplayFrame> kept;
  kept.reserve(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    ReplayFrame& f = frames[k];
    const bool keep = kept.empty() || k + 1 == frames.size() || !thinned_phase(f.phase) ||
                      f.phase != kept.back().phase || f.time_s >= kept.back().time_s + carry_interval_s - 1e-9;
    if (keep) kept.push_back(std::move(f));
  }
  return kept;
}

Replay picking_replay(const pick::PickingResult& run, const physics::CellLayout& layout, const PickingReplayOptions& options) {
  if (run.attempts.empty()) throw std::invalid_argument("picking replay: the run has no attempts");
  Replay replay;
  replay.title = options.title;
  replay.fates = picking_fates();
  replay.cell = layout;
  replay.speed = options.speed;
  for (const pick::AttemptRecord& a : run.attempts) {
    if (!a.table) {
      throw std::invalid_argument("picking replay: attempt " + std::to_string(a.index) +
                                  " was not recorded (run with PickingOptions::record)");
    }
  }
  const model::Scene& start = *run.attempts.front().table;
  replay.gripper = start.gripper();
  replay.objects = replay_objects(start);
  for (std::size_t k = 0; k < run.attempts.size(); ++k) {
    const pick::AttemptRecord& a = run.attempts[k];
    const model::Scene& table = *a.table;
    ReplayEpisode ep;
    ep.label = "attempt " + std::to_string(a.index) + (a.push ? ": push" : "");
    // a push's closed jaws come down at its start, the closing axis along it; its frames
    // carry them along the push.
    ep.grasp = a.push ? physics::push_start_pose(*a.push) : a.grasp;
    const std::vector<ReplayObject> objects = replay_objects(table);
    for (const ReplayObject& o : objects) {
      const auto same = std::find_if(replay.objects.begin(), replay.objects.end(), [&](const ReplayObject& r) { return r.id == o.id; });
      if (same != replay.objects.end()) {
        ep.objects.push_back(static_cast<std::size_t>(same - replay.objects.begin()));
      } else {  // not on the first table: cannot happen in the cell, kept for any other caller
        ep.objects.push_back(replay.objects.size());
        replay.objects.push_back(o);
      }
    }
    for (std::size_t i = 0; i < table.size(); ++i) {
      if (has(a.group, table.object(i).id())) ep.group.push_back(i);
    }
    ep.fates = attempt_fates(table, a);
    ep.outcome = std::string(physics::to_string(a.execution.outcome));
    ep.reason = a.execution.reason;
    if (a.observed && differs(table, *a.observed)) {
      for (const model::SceneObject& o : table.objects()) {
        const auto seen = a.observed->find(o.id());
        ep.observed.push_back(seen ? a.observed->object(*seen).pose() : o.pose());
      }
    }
    ep.metrics = running_metrics(run, k + 1);
    ep.camera_png.assign(a.overlay_png.begin(), a.overlay_png.end());
    // the arm's moves: the robot's, or the defaults the cell moves by.
    ep.approach_m = a.robot ? a.robot->pre_grasp_approach.desired_distance_m : options.approach_distance_m;
    ep.retreat_m = a.robot ? a.robot->post_grasp_retreat.desired_distance_m : options.lift_height_m;
    std::vector<std::size_t> group;
    for (const std::size_t i : ep.group) group.push_back(i);
    ep.plate_bottom_m = group.empty() ? 0.0 : grasp::plate_bottom_height(table, group);
    std::vector<ReplayFrame> cell_frames = thin_carry_frames(replay_frames(a.execution.frames), options.carry_frame_interval_s);
    // the open jaws come down until they close, or until they meet an object's top.
    double landing_m = 0.0;
    if (cell_frames.empty()) {
      for (std::size_t i = 0; i < table.size(); ++i) {
        if (ep.fates[i] == "landed_on") landing_m = std::max(landing_m, table.object(i).shape().height_m - ep.plate_bottom_m);
      }
    }
    auto [frames, descent_s] = approach_frames(table, *ep.approach_m, landing_m, options);
    if (a.push) {
      // a push comes down with its jaws closed.
      const double closed = physics::push_jaw_travel_m(table.gripper());
      for (ReplayFrame& f : frames) f.left_jaw_travel_m = f.right_jaw_travel_m = closed;
    }
    for (ReplayFrame& f : cell_frames) {
      f.time_s += descent_s;
      frames.push_back(std::move(f));
    }
    ep.frames = std::move(frames);
    replay.episodes.push_back(std::move(ep));
  }
  return replay;
}

}  // namespace mog::viz
