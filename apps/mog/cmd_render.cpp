// mog render: an SVG of a scene seen from above, with an optional grasp.

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "physics_flags.hpp"
#include "planner_flags.hpp"
#include "scene_flags.hpp"
#include "mog/grasp/ranking.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/plan_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/physics/mujoco_simulator.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/viz/replay_page.hpp"
#include "mog/viz/scene_render.hpp"

namespace mog::cli {

namespace {

struct RenderFlags {
  std::string scene;
  std::string grasp;
  std::string out;
  std::string html;
  double width_px = 900.0;
  std::string title;
  bool candidates = false;
  bool simulate = false;
  physics::PhysicsOptions physics;
  std::string group;
  CandidateFlags candidate_flags;
  ObservationFlags observation;
  grasp::Ranking ranking = grasp::Ranking::predicted;
};

// colours by reason, the way a grasp planner's debug view shows why grasps were rejected.
std::string reason_color(grasp::Reason r) {
  switch (r) {
    case grasp::Reason::admissible: return "#15803d";
    case grasp::Reason::collision: return "#dc2626";
    case grasp::Reason::too_wide: return "#525252";
    case grasp::Reason::area: return "#f59e0b";
    case grasp::Reason::diameter: return "#7c3aed";
  }
  return "#000000";
}

// every candidate as a spoke coloured by its reason, the best admissible one in full,
// a legend with the counts; the counts (and the best grasp) go into `result`.
void add_candidate_marks(const model::Scene& scene, const RenderFlags& f, std::vector<viz::GraspMark>& marks,
                         viz::RenderOptions& options, io::Json& result) {
  const grasp::GraspEvaluator ev(scene, group_of(scene, f.group));
  grasp::CandidateSet set = grasp::generate_candidates(ev, candidate_options(f.candidate_flags));
  grasp::rank_candidates(ev, set, {f.ranking, nullptr, std::nullopt});
  constexpr std::array kReasons{grasp::Reason::admissible, grasp::Reason::area, grasp::Reason::diameter,
                                grasp::Reason::too_wide, grasp::Reason::collision};
  std::array<std::size_t, kReasons.size()> count{};
  // collisions first so the collision-free candidates are drawn on top.
  for (const auto* list : {&set.colliding, &set.ranked}) {
    for (const grasp::Candidate& c : *list) {
      marks.push_back({.grasp = c.grasp, .color = reason_color(c.conditions.reason),
                       .style = viz::GraspMark::Style::spoke, .opacity = 0.85});
      const auto at = std::find(kReasons.begin(), kReasons.end(), c.conditions.reason) - kReasons.begin();
      ++count[static_cast<std::size_t>(at)];
    }
  }
  // the best-ranked admissible candidate in full: the planner simulates it first.
  const auto best = std::find_if(set.ranked.begin(), set.ranked.end(),
                                 [](const grasp::Candidate& c) { return c.conditions.reason == grasp::Reason::admissible; });
  if (best != set.ranked.end()) {
    marks.push_back({.grasp = best->grasp, .color = "#14532d", .style = viz::GraspMark::Style::full, .opacity = 0.8});
    result["best_admissible"] = io::grasp_to_json(best->grasp);
  }
  io::Json counts = io::Json::object();
  for (std::size_t k = 0; k < kReasons.size(); ++k) {
    const std::string name(grasp::to_string(kReasons[k]));
    counts[name] = count[k];
    options.legend.push_back({reason_color(kReasons[k]), name + " (" + std::to_string(count[k]) + ")"});
  }
  result["candidates"] = std::move(counts);
}

// the replay page of one simulated grasp: one episode.
std::string replay_page(const model::Scene& scene, const grasp::Grasp& g, const std::vector<std::size_t>& group,
                        const physics::SimulationResult& r, const RenderFlags& f) {
  viz::Replay replay;
  char title[160];
  std::snprintf(title, sizeof title, "grasp at x %.1f mm, y %.1f mm, theta %.1f deg on %s", 1e3 * g.x, 1e3 * g.y,
                g.theta * 180.0 / 3.141592653589793, f.scene.empty() ? "the default scene" : f.scene.c_str());
  replay.title = f.title.empty() ? title : f.title;
  replay.gripper = scene.gripper();
  replay.objects = viz::replay_objects(scene);
  replay.fates = viz::grasp_fates();
  replay.episodes.push_back(viz::simulation_episode(scene, g, group, r, "simulated grasp"));
  return viz::render_replay_html(replay);
}

// a simulated grasp: frames into the folder `f.out` (frame_0000.svg, ... and their list)
// and/or the replay page `f.html`.
void render_simulation(const Context& ctx, const model::Scene& scene, const grasp::Grasp& g,
                       const std::vector<std::size_t>& group, const RenderFlags& f, io::Json& result) {
  if (!f.out.empty()) io::ensure_writable_directory(f.out);
  if (!f.html.empty()) io::ensure_writable_file(f.html);
  const std::array<geom::Vec2, 1> focus{geom::Vec2{g.x, g.y}};
  const auto sim = physics::make_mujoco_simulator(scene, f.physics, focus);
  const physics::SimulationResult r = sim->simulate(g, group, true);
  result["simulation"] = io::simulation_to_json(scene, r);
  if (!f.html.empty()) {
    io::write_file_atomic(f.html, replay_page(scene, g, group, r, f));
    result["html"] = f.html;
  }
  if (f.out.empty()) {
    ctx.print(result);
    return;
  }
  viz::RenderOptions options;
  options.width_px = f.width_px;
  const std::vector<viz::GraspMark> open{{.grasp = g}};
  options.title = "t = 0.000 s";  // reserve room for the caption
  options.view = viz::fitted_view(scene, open, options);
  io::Json files = io::Json::array();
  for (std::size_t k = 0; k < r.frames.size(); ++k) {
    const physics::Frame& fr = r.frames[k];
    char title[160];
    std::snprintf(title, sizeof title, "t = %.3f s, %s, gap %.1f mm, lift %.1f mm%s", fr.time_s, fr.phase.c_str(),
                  1e3 * (scene.gripper().opening_m - fr.left_jaw_travel_m - fr.right_jaw_travel_m), 1e3 * fr.lift_m,
                  k + 1 == r.frames.size() ? (std::string(", ") + std::string(physics::to_string(r.verdict))).c_str() : "");
    options.title = title;
    options.poses = fr.poses;
    options.heights_m = fr.heights_m;
    const std::vector<viz::GraspMark> mark{{.grasp = g, .left_travel_m = fr.left_jaw_travel_m,
                                           .right_travel_m = fr.right_jaw_travel_m}};
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.svg", k);
    const std::string path = (std::filesystem::path(f.out) / name).string();
    io::write_file_atomic(path, viz::render_scene_svg(scene, mark, options));
    files.push_back(path);
  }
  result["frames"] = std::move(files);
  result["out"] = f.out;
  ctx.print(result);
}

}  // namespace

void add_render_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand("render", "Draw a scene (and a grasp) as SVG");
  auto f = std::make_shared<RenderFlags>();
  add_scene_flag(*cmd, f->scene);
  add_grasp_flag(*cmd, f->grasp, "grasp to draw");
  cmd->add_option("--out", f->out, "output SVG file (a folder of frames with --simulate)")->type_name("FILE.svg");
  cmd->add_option("--html", f->html,
                  "with --simulate: a replay page (one HTML file, no network needed) playing the simulated grasp")
      ->type_name("FILE.html");
  cmd->add_option("--width", f->width_px, "picture width in pixels")->check(CLI::Range(100.0, 10000.0));
  cmd->add_option("--title", f->title, "caption at the top");
  cmd->add_flag("--candidates", f->candidates,
                "draw every grasp candidate, coloured by its reason: admissible green, collision red, area "
                "orange, diameter purple, too_wide grey");
  cmd->add_option("--group", f->group, "with --candidates: ids of the objects to grasp (default: all)")
      ->type_name("ID,ID,...");
  add_candidate_flags(*cmd, f->candidate_flags);
  add_ranking_flag(*cmd, f->ranking, "with --candidates: which admissible candidate is drawn in full as the best");
  cmd->add_flag("--simulate", f->simulate,
                "with --grasp: simulate it and write frames seen from above into the folder given by --out");
  add_physics_flags(*cmd, f->physics);
  add_observation_flags(*cmd, f->observation);
  on_parsed(*cmd, action, [&ctx, f] {
    const ObservedScene observed = ctx.observe(f->scene, f->observation);
    const model::Scene& scene = observed.resolved.scene;
    std::vector<viz::GraspMark> marks;
    io::Json result = io::Json::object();
    observed.report_into(result);
    if (!f->grasp.empty()) {
      const grasp::Grasp g = io::parse_grasp(f->grasp, "--grasp");
      marks.push_back({.grasp = g});
      result["grasp"] = {g.x, g.y, g.theta};
    }
    viz::RenderOptions options;
    options.width_px = f->width_px;
    options.title = f->title;
    if (!f->html.empty() && !f->simulate) throw InputError("--html", {}, "needs --simulate (and --grasp)");
    if (f->out.empty() && f->html.empty()) throw InputError("--out", {}, "is required (or --html with --simulate)");
    if (f->simulate) {
      if (f->grasp.empty()) throw InputError("--simulate", {}, "needs --grasp X,Y,THETA");
      if (f->candidates) throw InputError("--simulate", {}, "cannot be combined with --candidates");
      render_simulation(ctx, scene, marks.front().grasp, group_of(scene, f->group), *f, result);
      return;
    }
    if (f->candidates) add_candidate_marks(scene, *f, marks, options, result);
    io::write_file_atomic(f->out, viz::render_scene_svg(scene, marks, options));
    result["out"] = f->out;
    result["objects"] = scene.size();
    ctx.print(result);
  });
}

}  // namespace mog::cli
