#include "pick_flags.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
#include <vector>

#include "physics_flags.hpp"
#include "scene_flags.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/model/input_error.hpp"
#include "mog/pick/simulated_cell.hpp"
#include "mog/viz/picking_render.hpp"
#include "mog/viz/picking_replay.hpp"

namespace mog::cli {

namespace {

bool noise_zero(const std::vector<double>& noise) { return noise[0] == 0.0 && noise[1] == 0.0; }

}  // namespace

void add_pick_run_flags(CLI::App& cmd, PickRunFlags& f, bool one_run, bool plant) {
  if (one_run) {
    cmd.add_option("--mode", f.mode,
                   "multi: the paper's picking system (largest groups first); single: one random object per attempt; "
                   "multi+push: multi with a cluster's sub-groups and pushes that gather it (docs/picking.md)")
        ->check(CLI::IsMember({"multi", "single", "multi+push"}))
        ->capture_default_str();
    cmd.add_option("--threads", f.threads, "simulations at once in the planner (the run does not change)")
        ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
        ->capture_default_str();
  }
  cmd.add_option("--pose-noise", f.pose_noise,
                 plant ? "the camera's pose error in the cell: standard deviations of x and y (m) and of the yaw (rad)"
                       : "the camera's pose error: standard deviations of x and y (m) and of the yaw (rad); the table "
                         "changed when an object moved beyond what it explains, and observations may overlap by what it "
                         "explains")
      ->type_name("SXY,STH")
      ->capture_default_str();
  if (plant) {
    cmd.add_option("--perception", f.perception,
                   "the cell's camera: pose-noise (the true poses plus --pose-noise) or rgbd (a rendered RGB-D frame of "
                   "the table, perceived; the planner told each object's perceived pose sigma)")
        ->check(CLI::IsMember({"pose-noise", "rgbd"}))
        ->capture_default_str();
    add_camera_look_flags(cmd, f.look);
  }
  cmd.add_option("--motion-time", f.motion_time_s, "the arm's motion time per attempt (s), added to planning time for PPH")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  cmd.add_option("--max-attempts", f.max_attempts, "stop after this many attempts")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd.add_option("--push-time", f.push.fixed_time_s,
                 "multi+push: a push's time besides its straight move at 0.1 m/s (s), counted in PPH")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  cmd.add_option("--push-reach", f.push.reach_m,
                 "multi+push: objects chained this close form the cluster a push gathers (m)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--gather-reach", f.push.gather_reach_m,
                 "multi+push: a lone object (none other within --push-reach) this close to a cluster joins it, to be pushed to it (m; 0: none)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--time-limit", f.time_limit_s, "stop once the attempts' planning + motion time reaches this (s); 0: none")
      ->check(CLI::Range(0.0, 1e7))
      ->capture_default_str();
  if (plant) {
    cmd.add_option("--plant-object-friction", f.object_friction, "the cell's friction between objects")
        ->check(CLI::Range(0.0, 5.0))
        ->capture_default_str();
    cmd.add_option("--plant-table-friction", f.table_friction, "the cell's friction between objects and the table")
        ->check(CLI::Range(0.0, 5.0))
        ->capture_default_str();
    cmd.add_option("--plant-jaw-friction", f.jaw_friction, "the cell's friction between the jaw pads and objects")
        ->check(CLI::Range(0.0, 5.0))
        ->capture_default_str();
    cmd.add_option("--arm-speed", f.arm_speed_mps, "the cell's arm: peak speed of the lift and carry (m/s)")
        ->check(CLI::Range(0.01, 5.0))
        ->capture_default_str();
  }
  add_ranking_flag(cmd, f.ranking,
                   "the planner's order of candidates: predicted (mog's) or area (the paper's: total area)");
  cmd.add_option("--pose-sigma", f.pose_sigma,
                 "tell the planner the camera's pose error (SXY,STH in m, rad): it ranks on perturbed copies of "
                 "each observation and verifies its grasp on a few (default: it plans on the poses as seen)")
      ->type_name("SXY,STH");
  add_landing_risk_flag(cmd, f.landing_risk);
  add_candidate_flags(cmd, f.candidates);
  add_physics_flags(cmd, f.physics, &f.physics_given);
}

void add_robot_flag(CLI::App& cmd, std::string& file) {
  cmd.add_option("--robot", file,
                 "the robot block (JSON: base_from_table, the TCP offset, approach, lift, bin drop, neutral yaw; "
                 "docs/robot.md): each step also gives its grasp as poses in the robot's base frame")
      ->type_name("FILE");
}

void check_criterion(const PickRunFlags& f, const pick::PickingOptions& options, std::span<const pick::PickMode> modes) {
  if (f.physics_given.criterion) pick::check_criterion_given(options, modes, "--criterion", "--friction-model frictionless");
}

pick::PickingOptions picking_options(const PickRunFlags& f) {
  pick::PickingOptions o;
  o.mode = *pick::parse_pick_mode(f.mode);
  o.planner.candidates = candidate_options(f.candidates);
  o.planner.seed = o.planner.candidates.seed;
  o.planner.threads = f.threads;
  o.planner.ranking = f.ranking;
  o.planner.pose_sigma = pose_sigma_of(f.pose_sigma);
  o.planner.max_landing_risk = f.landing_risk;
  o.push = f.push;
  o.planner_physics = f.physics;
  o.friction_model = f.physics_given.friction_model;
  check_criterion(f, o, std::span<const pick::PickMode>(&o.mode, 1));
  o.seed = o.planner.candidates.seed;
  const std::vector<double> noise = io::parse_numbers(f.pose_noise, "--pose-noise", {"SXY", "STH"}, "metres, radians");
  o.camera.noise = {noise[0], noise[1]};
  model::validate_pose_sigma(o.camera.noise, "--pose-noise");
  o.camera.resolve = pick::camera_observation_options(o.camera.noise);
  o.camera.kind = *pick::parse_camera_kind(f.perception);
  if (o.camera.kind == pick::CameraKind::rgbd) {
    if (!noise_zero(noise)) throw InputError("--pose-noise", {}, "is the other camera model; give it without --perception rgbd");
    o.camera.rgbd.camera = camera_of(f.look);
    o.camera.rgbd.render = camera_render_options(f.look);
  }
  o.motion_time_s = f.motion_time_s;
  o.max_attempts = f.max_attempts;
  o.time_limit_s = f.time_limit_s;
  return o;
}

physics::CellOptions cell_options(const PickRunFlags& f) {
  physics::CellOptions c = physics::default_cell_options();
  c.physics.object_friction = f.object_friction;
  c.physics.object_lift_friction = f.object_friction;
  c.physics.table_friction = f.table_friction;
  c.physics.jaw_friction = f.jaw_friction;
  c.arm_speed_mps = f.arm_speed_mps;
  return c;
}

void write_replay(const std::string& dir, const pick::PickingResult& r, const physics::CellLayout& layout, io::Json& files) {
  for (const pick::AttemptRecord& a : r.attempts) {
    char name[32];
    std::snprintf(name, sizeof name, "attempt_%03zu.svg", a.index);
    const std::string path = (std::filesystem::path(dir) / name).string();
    io::write_file_atomic(path, viz::render_attempt_svg(*a.table, a, layout));
    files.push_back(path);
    if (!a.overlay_png.empty()) {
      // what the RGB-D camera saw, the estimate drawn over it (the true table in thin lines)
      std::snprintf(name, sizeof name, "attempt_%03zu_frame.png", a.index);
      const std::string png = (std::filesystem::path(dir) / name).string();
      io::write_file_atomic(png, std::string_view(reinterpret_cast<const char*>(a.overlay_png.data()), a.overlay_png.size()));
      files.push_back(png);
    }
  }
  const std::string path = (std::filesystem::path(dir) / "final.svg").string();
  io::write_file_atomic(path, viz::render_final_table_svg(*r.final_table, r, layout));
  files.push_back(path);
}

void write_replay_page(const std::string& path, const pick::PickingResult& r, const physics::CellLayout& layout,
                       const std::string& table_name) {
  if (r.attempts.empty()) throw InputError(path, {}, "no replay page: the run made no attempt (" + r.stop_detail + ")");
  viz::PickingReplayOptions options;
  options.title = std::string(r.mode == pick::PickMode::single ? "single" : pick::to_string(r.mode)) + "-object picking of " + table_name;
  io::write_file_atomic(path, viz::render_replay_html(viz::picking_replay(r, layout, options)));
}

pick::PickingResult run_pick(const model::Scene& table, const pick::PickingOptions& options, const physics::CellOptions& cell,
                             std::ostream* progress) {
  const std::unique_ptr<physics::PickingCell> plant = physics::make_mujoco_cell(table, cell);
  const auto report = [progress](const pick::AttemptRecord& a, std::size_t left) {
    if (progress == nullptr) return;
    *progress << "pick: attempt " << a.index << ": " << physics::to_string(a.execution.outcome) << ", "
              << a.execution.picked.size() << " picked, " << left << " objects left\n";
    progress->flush();
  };
  return pick::run_picking(*plant, options, report);
}

}  // namespace mog::cli
