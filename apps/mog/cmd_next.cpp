// mog next: the picking system one step at a time, for a robot script in any language:
// the next grasp on an observed table, the run's memory kept in a state file.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "pick_flags.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/json_write.hpp"
#include "mog/io/options_json.hpp"
#include "mog/io/pick_json.hpp"
#include "mog/io/picker_json.hpp"
#include "mog/io/robot_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/pick/object_groups.hpp"
#include "mog/pick/picker.hpp"

namespace mog::cli {

namespace {

struct NextFlags {
  std::string scene;
  std::string state;
  std::string report;
  std::string robot;
  bool groups = false;
  PickRunFlags run;
};

// the flags that set the run's options, and the fields of the options' JSON each sets:
// fixed once a state file holds them.
struct OptionFlag {
  const char* flag;
  std::vector<const char*> fields;  // JSON pointers into picking_options_state_to_json
};
const std::vector<OptionFlag>& option_flags() {
  static const std::vector<OptionFlag> flags{
      {"--mode", {"/mode"}},
      {"--threads", {"/planner/threads"}},
      {"--pose-noise", {"/camera"}},
      {"--motion-time", {"/motion_time_s"}},
      {"--max-attempts", {"/max_attempts"}},
      {"--time-limit", {"/time_limit_s"}},
      {"--ranking", {"/planner/ranking"}},
      {"--pose-sigma", {"/planner/pose_sigma"}},
      {"--positions", {"/planner/candidates/positions"}},
      {"--orientations", {"/planner/candidates/orientations"}},
      // what the mode plans with, not the fields as given: multi+push has its own defaults.
      {"--object-orientations", {"/resolved/object_orientations"}},
      {"--friction-model", {"/resolved/friction_model", "/resolved/planner_physics"}},
      {"--scheme", {"/planner/candidates/scheme"}},
      {"--seed", {"/seed", "/planner/seed", "/planner/candidates/seed"}},
      {"--physics", {"/planner_physics"}},
      {"--criterion", {"/planner_physics/criterion"}},
      {"--object-model", {"/planner_physics/hollow_objects"}},
      {"--robot", {"/robot"}},
  };
  return flags;
}

// the options' JSON, with what the mode plans with under "resolved".
io::Json with_resolved(const pick::PickingOptions& o) {
  io::Json j = io::picking_options_state_to_json(o);
  j["resolved"] = io::mode_planner_to_json(o);
  j["resolved"]["planner_physics"] = io::physics_options_to_json(pick::mode_planner_physics(o));
  return j;
}

pick::PickingOptions options_of(const NextFlags& f) {
  pick::PickingOptions o = picking_options(f.run);
  if (!f.robot.empty()) o.robot = io::load_robot(f.robot);
  return o;
}

// the picker of the state file, or a new one; options given with an existing state must
// be the state's.
pick::Picker picker_of(const CLI::App& cmd, const NextFlags& f) {
  if (f.state.empty() || !std::filesystem::exists(f.state)) return pick::Picker(options_of(f));
  pick::PickerState state;
  try {
    state = io::picker_state_from_json(io::parse_json(io::read_text_file(f.state), f.state));
  } catch (const InputError& e) {
    if (!e.source().empty()) throw;
    throw e.with_source(f.state);
  }
  pick::PickingOptions given_options = options_of(f);
  if (cmd.count("--mode") == 0) given_options.mode = state.options.mode;  // the state's mode decides the defaults
  const io::Json given = with_resolved(given_options);
  const io::Json held = with_resolved(state.options);
  for (const OptionFlag& o : option_flags()) {
    if (cmd.count(o.flag) == 0) continue;
    for (const char* field : o.fields) {
      const io::Json::json_pointer at(field);
      if (given[at] != held[at]) {
        throw InputError(o.flag, {},
                         "differs from the options the state file " + f.state +
                             " holds (they are fixed when it is made): drop the flag, or start a new state file");
      }
    }
  }
  try {
    return pick::Picker::from_state(std::move(state));
  } catch (const std::invalid_argument& e) {
    throw InputError(f.state, "options", e.what());
  }
}

}  // namespace

void add_next_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "next", "The picking system's next step on an observed table (Alg. 1, one attempt per call), for a robot script");
  auto f = std::make_shared<NextFlags>();
  cmd->add_option("--scene", f->scene, "the table as the camera sees it now (a scene file; \"objects\": [] is a clear table)")->type_name("FILE")->required();
  cmd->add_option("--state", f->state,
                  "the run's state: read when it exists (its options are the run's), written atomically after the step "
                  "(without it: a one-shot step on a fresh run)")
      ->type_name("FILE");
  cmd->add_option("--report", f->report,
                  "what the last step did, before planning the next: picked:ID,ID (those reached the bin), picked "
                  "(something did: the observation tells what) or failed; without it the observation tells")
      ->type_name("OUTCOME");
  add_robot_flag(*cmd, f->robot);
  cmd->add_flag("--groups", f->groups,
                "also print the observation's object groups (ids), largest first: the order Alg. 1 plans them in "
                "(multi mode)");
  add_pick_run_flags(*cmd, f->run, true, false);
  on_parsed(*cmd, action, [&ctx, cmd, f] {
    const model::ObjectLibrary lib = ctx.library();
    if (!f->state.empty()) io::ensure_writable_file(f->state);
    pick::Picker picker = picker_of(*cmd, *f);
    if (!f->report.empty()) {
      const pick::StepReport report = io::parse_report(f->report, "--report");
      const std::optional<pick::Step> pending = picker.pending();
      if (!pending) {
        throw InputError("--report", {},
                         f->state.empty() ? "needs --state: a fresh run has no step to report on"
                                          : "the state file " + f->state + " has no step waiting for its outcome");
      }
      try {
        picker.report(*pending, report);
      } catch (const InputError& e) {
        throw InputError("--report", e.path(), e.message());
      }
    }
    const model::ResolvedObservation seen = io::load_table_observation(f->scene, lib, picker.options().camera.resolve);
    ctx.note_adjustments(seen);
    const std::optional<pick::Step> step = picker.next(seen);
    if (!f->state.empty()) {
      io::write_file_atomic(f->state, io::to_pretty_json(io::picker_state_to_json(picker.state())));
    }
    io::Json j = io::Json::object();
    j["step"] = step ? io::step_to_json(*step) : io::Json(nullptr);
    if (!step) {
      const pick::PickingResult r = picker.result();
      j["stop"] = io::Json{{"reason", std::string(pick::to_string(r.stop))}, {"detail", r.stop_detail}};
    }
    j["metrics"] = io::metrics_to_json(picker.metrics());
    if (!seen.adjustments.empty()) {
      j["observation"] = io::observation_to_json(seen, picker.options().camera.resolve.overlap_tolerance_m);
    }
    if (f->groups) {
      std::vector<pick::ObjectGroup> groups = pick::create_object_groups(seen.scene, pick::group_radius(seen.scene.gripper()));
      pick::rank_object_groups(groups);
      io::Json list = io::Json::array();
      for (const pick::ObjectGroup& g : groups) list.push_back(io::ids_to_json(seen.scene, g));
      j["groups"] = std::move(list);
    }
    if (!f->state.empty()) j["state"] = f->state;
    ctx.print(j);
  });
}

}  // namespace mog::cli
