#include "mog/viz/replay_page.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "mog/io/scene_json.hpp"
#include "mog/model/color.hpp"
#include "mog/viz/svg.hpp"

namespace mog::viz {

// the page's HTML, CSS and script (src/viz/replay_page.html), compiled in.
std::string_view replay_page_template();

namespace {

constexpr std::string_view kDataMark = "<!--MOG_REPLAY_DATA-->";

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("replay: " + what);
}

bool finite_pose(const geom::Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

// physics::Frame and ReplayFrame alike.
template <class Frame>
bool finite_frame(const Frame& f) {
  return std::all_of(f.poses.begin(), f.poses.end(), finite_pose) &&
         std::all_of(f.heights_m.begin(), f.heights_m.end(), [](double h) { return std::isfinite(h); }) &&
         std::isfinite(f.time_s) && std::isfinite(f.left_jaw_travel_m) && std::isfinite(f.right_jaw_travel_m) &&
         std::isfinite(f.lift_m) && std::isfinite(f.gripper_offset_m.x) && std::isfinite(f.gripper_offset_m.y);
}

// the page draws at a fraction of a millimetre: lengths to 10 um, angles to 1e-4 rad and
// times to 0.1 ms halve the frames of full precision (docs/replay.md). `per_unit` is a power of ten, exact in a double, so the quotient is the double nearest
// the decimal and prints as it; + 0.0 turns -0 into 0.
double rounded(double v, double per_unit) { return std::round(v * per_unit) / per_unit + 0.0; }
double length(double v) { return rounded(v, 1e5); }

io::Json pose_json(const geom::Pose2& p) { return io::Json::array({length(p.x), length(p.y), rounded(p.theta, 1e4)}); }
io::Json point_json(const geom::Vec2& p) { return io::Json::array({length(p.x), length(p.y)}); }

io::Json rect_json(const physics::Rect& r) {
  return io::Json{{"center", point_json(r.center)}, {"size", io::Json::array({length(r.size_x_m), length(r.size_y_m)})}};
}

bool finite_rect(const physics::Rect& r) {
  return std::isfinite(r.center.x) && std::isfinite(r.center.y) && std::isfinite(r.size_x_m) &&
         std::isfinite(r.size_y_m) && r.size_x_m > 0.0 && r.size_y_m > 0.0;
}

// the outcomes the page knows how to colour: of a simulated grasp, and of a picking attempt.
constexpr std::array<std::string_view, 7> kOutcomes{"success", "failure", "inconclusive", "picked", "missed", "jaws_landed", "pushed"};

}  // namespace

std::vector<ReplayFate> grasp_fates() {
  return {
      {"picked", "#22c55e", "in the group and lifted with the gripper"},
      {"missed", "#ef4444", "in the group but not lifted"},
      {"carried", "#14b8a6", "outside the group, lifted too"},
      {"untouched", "#cbd5e1", "outside the group, left on the table"},
      {"unknown", "#f59e0b", "in the group; the simulation was inconclusive"},
  };
}

std::vector<ReplayObject> replay_objects(const model::Scene& scene) {
  std::vector<ReplayObject> objects;
  objects.reserve(scene.size());
  for (const model::SceneObject& o : scene.objects()) {
    const std::span<const geom::Vec2> v = o.shape().footprint.vertices();
    objects.push_back({.id = o.id(), .color = model::to_hex(o.shape().color),
                       .vertices_O = {v.begin(), v.end()}, .height_m = o.shape().height_m});
  }
  return objects;
}

std::vector<ReplayFrame> replay_frames(std::span<const physics::Frame> frames) {
  std::vector<ReplayFrame> out;
  out.reserve(frames.size());
  for (const physics::Frame& f : frames) {
    if (!finite_frame(f)) break;  // a broken simulation: show what came before
    out.push_back({.time_s = f.time_s, .phase = f.phase, .poses = f.poses, .heights_m = f.heights_m,
                   .left_jaw_travel_m = f.left_jaw_travel_m, .right_jaw_travel_m = f.right_jaw_travel_m,
                   .lift_m = f.lift_m, .gripper_offset_m = f.gripper_offset_m});
  }
  return out;
}

ReplayFrame still_frame(const model::Scene& scene, std::string phase) {
  ReplayFrame f{.time_s = 0.0, .phase = std::move(phase), .poses = {}, .heights_m = {}};
  for (const model::SceneObject& o : scene.objects()) f.poses.push_back(o.pose());
  f.heights_m.assign(scene.size(), 0.0);
  return f;
}

ReplayEpisode simulation_episode(const model::Scene& scene, const grasp::Grasp& g, std::span<const std::size_t> group,
                                 const physics::SimulationResult& r, std::string label) {
  ReplayEpisode ep;
  ep.label = std::move(label);
  ep.grasp = g;
  for (std::size_t i = 0; i < scene.size(); ++i) ep.objects.push_back(i);
  ep.group.assign(group.begin(), group.end());
  ep.outcome = std::string(physics::to_string(r.verdict));
  ep.reason = r.reason;
  const bool lifts = r.criterion != physics::SuccessCriterion::gap;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const bool in_group = std::find(group.begin(), group.end(), i) != group.end();
    const bool held = std::find(r.held.begin(), r.held.end(), i) != r.held.end();
    if (r.verdict == physics::Verdict::inconclusive) {
      ep.fates.emplace_back(in_group ? "unknown" : "untouched");
    } else if (in_group) {
      // the gap criterion does not lift: a success holds the whole group between the jaws.
      const bool picked = lifts ? held : r.verdict == physics::Verdict::success;
      ep.fates.emplace_back(picked ? "picked" : "missed");
    } else {
      ep.fates.emplace_back(held ? "carried" : "untouched");
    }
  }
  ep.frames = replay_frames(r.frames);
  if (ep.frames.empty()) {  // no frames recorded: before and after
    const ReplayFrame before = still_frame(scene, "close");
    ep.frames.push_back(before);
    if (r.final_poses.size() == scene.size() &&
        std::all_of(r.final_poses.begin(), r.final_poses.end(), finite_pose) && std::isfinite(r.final_gap_m)) {
      ReplayFrame after = before;
      after.time_s = r.sim_time_s;
      after.phase = "end";
      after.poses = r.final_poses;
      const double travel = 0.5 * std::max(0.0, scene.gripper().opening_m - r.final_gap_m);
      after.left_jaw_travel_m = travel;
      after.right_jaw_travel_m = travel;
      ep.frames.push_back(std::move(after));
    }
  }
  std::size_t held_in_group = 0;
  for (const std::size_t i : group) held_in_group += ep.fates[i] == "picked" ? std::size_t{1} : std::size_t{0};
  const std::vector<ReplayMetric> metrics = {
      {"group objects picked", static_cast<double>(held_in_group), "of " + std::to_string(group.size())},
      {"objects lifted", static_cast<double>(r.held.size()), ""},
      {"final gap", 1e3 * r.final_gap_m, "mm"},
      {"h_fmin", 1e3 * r.h_fmin_m, "mm"},
      {"steps", static_cast<double>(r.steps), ""},
      {"simulated time", 1e3 * r.sim_time_s, "ms"},
  };
  // a broken simulation may leave a gap that is not a number: leave it out.
  std::copy_if(metrics.begin(), metrics.end(), std::back_inserter(ep.metrics),
               [](const ReplayMetric& m) { return std::isfinite(m.value); });
  return ep;
}

void validate_replay(const Replay& replay) {
  require(!replay.episodes.empty(), "no episodes");
  require(std::find(kReplaySpeeds.begin(), kReplaySpeeds.end(), replay.speed) != kReplaySpeeds.end(),
          "speed " + std::to_string(replay.speed) + " is not one the page offers");
  if (replay.cell) require(finite_rect(replay.cell->table) && finite_rect(replay.cell->bin), "the cell's table or bin is not a finite, non-empty rectangle");
  for (const ReplayObject& o : replay.objects) {
    require(o.vertices_O.size() >= 3, "object \"" + o.id + "\" has fewer than 3 vertices");
    require(model::parse_color(o.color).has_value(), "object \"" + o.id + "\" has colour \"" + o.color + "\"");
  }
  for (const ReplayFate& f : replay.fates) {
    require(model::parse_color(f.color).has_value(), "fate \"" + f.name + "\" has colour \"" + f.color + "\"");
  }
  for (std::size_t e = 0; e < replay.episodes.size(); ++e) {
    const ReplayEpisode& ep = replay.episodes[e];
    const std::string where = "episode " + std::to_string(e) + ": ";
    const std::size_t n = ep.objects.size();
    for (const std::size_t o : ep.objects) require(o < replay.objects.size(), where + "object index out of range");
    for (const std::size_t k : ep.group) require(k < n, where + "group position out of range");
    require(ep.fates.size() == n, where + "needs one fate per object");
    for (const std::string& fate : ep.fates) {
      const bool known =
          std::any_of(replay.fates.begin(), replay.fates.end(), [&](const ReplayFate& f) { return f.name == fate; });
      if (known) continue;
      std::string what = where;
      what.append("unknown fate \"").append(fate).append("\"");
      require(false, what);
    }
    require(std::find(kOutcomes.begin(), kOutcomes.end(), ep.outcome) != kOutcomes.end(),
            where + "unknown outcome \"" + ep.outcome + "\"");
    require(ep.observed.empty() || ep.observed.size() == n, where + "needs one observed pose per object, or none");
    require(std::all_of(ep.observed.begin(), ep.observed.end(), finite_pose), where + "an observed pose is not finite");
    require(!ep.frames.empty(), where + "no frames");
    if (ep.approach_m) {
      require(std::isfinite(*ep.approach_m) && *ep.approach_m >= 0.0 && std::isfinite(ep.retreat_m) && ep.retreat_m >= 0.0 &&
                  std::isfinite(ep.plate_bottom_m) && ep.plate_bottom_m >= 0.0,
              where + "the approach, retreat and plate height must be finite and not negative");
    }
    require(std::isfinite(ep.grasp.x) && std::isfinite(ep.grasp.y) && std::isfinite(ep.grasp.theta),
            where + "the grasp is not finite");
    for (const ReplayMetric& m : ep.metrics) require(std::isfinite(m.value), where + "metric \"" + m.name + "\" is not finite");
    for (const ReplayFrame& f : ep.frames) {
      require(f.poses.size() == n, where + "a frame needs one pose per object");
      require(finite_frame(f), where + "a frame holds a number that is not finite");
      require(f.heights_m.empty() || f.heights_m.size() == n, where + "a frame needs one height per object");
    }
  }
}

io::Json replay_to_json(const Replay& replay) {
  using io::Json;
  Json objects = Json::array();
  for (const ReplayObject& o : replay.objects) {
    Json v = Json::array();
    for (const geom::Vec2& p : o.vertices_O) v.push_back({p.x, p.y});
    objects.push_back({{"id", o.id}, {"color", o.color}, {"vertices", std::move(v)}, {"height", o.height_m}});
  }
  Json fates = Json::array();
  for (const ReplayFate& f : replay.fates) {
    fates.push_back({{"name", f.name}, {"color", f.color}, {"description", f.description}});
  }
  Json episodes = Json::array();
  for (const ReplayEpisode& ep : replay.episodes) {
    const std::size_t n = ep.objects.size();
    const auto height = [](const ReplayFrame& f, std::size_t i) { return f.heights_m.empty() ? 0.0 : length(f.heights_m[i]); };
    // the frames carry only the objects that move: in a picking cell most of the table
    // lies still through an attempt.
    const ReplayFrame& first = ep.frames.front();
    std::vector<std::size_t> moving;
    for (std::size_t i = 0; i < n; ++i) {
      const bool moves = std::any_of(ep.frames.begin(), ep.frames.end(), [&](const ReplayFrame& f) {
        return pose_json(f.poses[i]) != pose_json(first.poses[i]) || height(f, i) != height(first, i);
      });
      if (moves) moving.push_back(i);
    }
    Json start = Json::array();
    Json start_heights = Json::array();
    for (std::size_t i = 0; i < n; ++i) {
      start.push_back(pose_json(first.poses[i]));
      start_heights.push_back(height(first, i));
    }
    Json frames = Json::array();
    for (const ReplayFrame& f : ep.frames) {
      Json poses = Json::array();
      Json heights = Json::array();
      for (const std::size_t i : moving) {
        poses.push_back(pose_json(f.poses[i]));
        heights.push_back(height(f, i));
      }
      frames.push_back({{"time", rounded(f.time_s, 1e4)},
                        {"phase", f.phase},
                        {"poses", std::move(poses)},
                        {"heights", std::move(heights)},
                        {"left_jaw_travel", length(f.left_jaw_travel_m)},
                        {"right_jaw_travel", length(f.right_jaw_travel_m)},
                        {"lift", length(f.lift_m)},
                        {"gripper_offset", point_json(f.gripper_offset_m)}});
    }
    Json metrics = Json::array();
    for (const ReplayMetric& m : ep.metrics) metrics.push_back({{"name", m.name}, {"value", m.value}, {"unit", m.unit}});
    Json e = Json::object();
    e["label"] = ep.label;
    e["grasp"] = Json::array({ep.grasp.x, ep.grasp.y, ep.grasp.theta});
    e["objects"] = ep.objects;
    e["group"] = ep.group;
    e["fates"] = ep.fates;
    e["outcome"] = ep.outcome;
    e["reason"] = ep.reason;
    e["metrics"] = std::move(metrics);
    e["poses"] = std::move(start);
    e["heights"] = std::move(start_heights);
    if (!ep.observed.empty()) {
      Json observed = Json::array();
      for (const geom::Pose2& p : ep.observed) observed.push_back(pose_json(p));
      e["observed"] = std::move(observed);
    }
    if (!ep.camera_png.empty()) e["camera"] = "data:image/png;base64," + base64(ep.camera_png);
    e["moving"] = std::move(moving);
    e["frames"] = std::move(frames);
    if (ep.approach_m) {
      e["approach"] = length(*ep.approach_m);
      e["retreat"] = length(ep.retreat_m);
      e["plate_bottom"] = length(ep.plate_bottom_m);
    }
    episodes.push_back(std::move(e));
  }
  Json doc = Json::object();
  doc["format"] = "mog-replay";
  doc["version"] = 2;
  doc["title"] = replay.title;
  doc["speed"] = replay.speed;
  doc["gripper"] = io::gripper_to_json(replay.gripper);
  if (replay.cell) doc["cell"] = Json{{"table", rect_json(replay.cell->table)}, {"bin", rect_json(replay.cell->bin)}};
  doc["objects"] = std::move(objects);
  doc["fates"] = std::move(fates);
  doc["episodes"] = std::move(episodes);
  return doc;
}

std::string render_replay_html(const Replay& replay) {
  validate_replay(replay);
  const std::string json = replay_to_json(replay).dump(-1, ' ', false, io::Json::error_handler_t::replace);
  // inside <script> only "</" could end the element early; "<" appears only in strings.
  std::string data;
  data.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      data += "\\u003c";
    } else {
      data += c;
    }
  }
  const std::string_view page = replay_page_template();
  const std::size_t at = page.find(kDataMark);
  if (at == std::string_view::npos) throw std::logic_error("replay page template lacks its data mark");
  std::string html;
  html.reserve(page.size() + data.size());
  html.append(page.substr(0, at));
  html.append(data);
  html.append(page.substr(at + kDataMark.size()));
  return html;
}

}  // namespace mog::viz
