// mog render: an SVG of a scene seen from above, with an optional grasp.

#include <algorithm>
#include <array>
#include <memory>

#include "commands.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/scene_render.hpp"

namespace mog::cli {

namespace {

struct RenderFlags {
  std::string scene;
  std::string grasp;
  std::string out;
  double width_px = 900.0;
  std::string title;
  bool candidates = false;
  std::string group;
  CandidateFlags candidate_flags;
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

}  // namespace

void add_render_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand("render", "Draw a scene (and a grasp) as SVG");
  auto f = std::make_shared<RenderFlags>();
  cmd->add_option("--scene", f->scene, "scene JSON file (default: the built-in default scene)")->type_name("FILE");
  cmd->add_option("--grasp", f->grasp, "grasp to draw: X,Y,THETA (m, m, rad); theta is the closing axis")
      ->type_name("X,Y,THETA");
  cmd->add_option("--out", f->out, "output SVG file")->required()->type_name("FILE.svg");
  cmd->add_option("--width", f->width_px, "picture width in pixels")->check(CLI::Range(100.0, 10000.0));
  cmd->add_option("--title", f->title, "caption at the top");
  cmd->add_flag("--candidates", f->candidates,
                "draw every grasp candidate, coloured by its reason: admissible green, collision red, area "
                "orange, diameter purple, too_wide grey");
  cmd->add_option("--group", f->group, "with --candidates: ids of the objects to grasp (default: all)")
      ->type_name("ID,ID,...");
  add_candidate_flags(*cmd, f->candidate_flags);
  cmd->callback([&ctx, &action, f] {
    action = [&ctx, f] {
      const model::ObjectLibrary lib = ctx.library();
      const model::Scene scene = ctx.scene(f->scene, lib);
      std::vector<io::GraspMark> marks;
      io::Json result = io::Json::object();
      if (!f->grasp.empty()) {
        const grasp::Grasp g = io::parse_grasp(f->grasp, "--grasp");
        marks.push_back({.grasp = g});
        result["grasp"] = {g.x, g.y, g.theta};
      }
      io::RenderOptions options;
      options.width_px = f->width_px;
      options.title = f->title;
      if (f->candidates) {
        const grasp::GraspEvaluator ev(scene, group_of(scene, f->group));
        const grasp::CandidateSet set = grasp::generate_candidates(ev, candidate_options(f->candidate_flags));
        constexpr std::array kReasons{grasp::Reason::admissible, grasp::Reason::area, grasp::Reason::diameter,
                                      grasp::Reason::too_wide, grasp::Reason::collision};
        std::array<std::size_t, kReasons.size()> count{};
        // collisions first so the collision-free candidates are drawn on top.
        for (const auto* list : {&set.colliding, &set.ranked}) {
          for (const grasp::Candidate& c : *list) {
            marks.push_back({.grasp = c.grasp, .color = reason_color(c.conditions.reason),
                             .style = io::GraspMark::Style::spoke, .opacity = 0.85});
            const auto at = std::find(kReasons.begin(), kReasons.end(), c.conditions.reason) - kReasons.begin();
            ++count[static_cast<std::size_t>(at)];
          }
        }
        // the best-ranked admissible candidate in full: the planner simulates it first.
        const auto best = std::find_if(set.ranked.begin(), set.ranked.end(), [](const grasp::Candidate& c) {
          return c.conditions.reason == grasp::Reason::admissible;
        });
        if (best != set.ranked.end()) {
          marks.push_back({.grasp = best->grasp, .color = "#14532d", .style = io::GraspMark::Style::full, .opacity = 0.8});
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
      io::write_file_atomic(f->out, io::render_scene_svg(scene, marks, options));
      result["out"] = f->out;
      result["objects"] = scene.size();
      ctx.print(result);
    };
  });
}

}  // namespace mog::cli
