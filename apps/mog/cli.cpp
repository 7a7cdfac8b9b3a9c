#include "cli.hpp"

#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "commands.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/json_write.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace mog::cli {

namespace {
// MOG_VERSION is CMake's project(VERSION), defined by apps/CMakeLists.txt.
constexpr const char* kVersionLine = "mog " MOG_VERSION;
}  // namespace

model::ObjectLibrary Context::library() const { return io::load_library(library_files); }

model::Scene Context::scene(const std::string& path, const model::ObjectLibrary& lib) const {
  if (path.empty()) return io::parse_scene(io::default_scene_text(), "<default scene>", lib);
  return io::load_scene(path, lib);
}

ObservedScene Context::observe(const std::string& path, const model::ObjectLibrary& lib,
                               const ObservationFlags& flags) const {
  if (flags.strict) {
    if (!flags.overlap_tolerance.empty()) {
      throw InputError("--overlap-tolerance", {}, "cannot be combined with --strict (which allows no overlap)");
    }
    return {model::ResolvedObservation{scene(path, lib), {}, {}, 0.0, 0}, model::kOverlapTolerance};
  }
  const model::ObservationOptions options = observation_options(flags);
  ObservedScene s{path.empty() ? io::parse_observation(io::default_scene_text(), "<default scene>", lib, options)
                               : io::load_observation(path, lib, options),
                  options.overlap_tolerance_m};
  note_adjustments(s.resolved);
  return s;
}

void Context::note_adjustments(const model::ResolvedObservation& resolved) const {
  if (err == nullptr) return;
  for (const model::PoseAdjustment& a : resolved.adjustments) {
    char mm[32];
    std::snprintf(mm, sizeof mm, "%.3f mm", 1e3 * a.distance_m);
    *err << "mog: note: moved object \"" << resolved.scene.object(a.index).id() << "\" by " << mm
         << " to separate overlapping objects\n";
  }
}

void ObservedScene::report_into(io::Json& result) const {
  if (!resolved.adjustments.empty()) result["observation"] = io::observation_to_json(resolved, overlap_tolerance_m);
}

void Context::print(const io::Json& result) const {
  *out << io::to_pretty_json(result);
  out->flush();
}

void add_scene_flag(CLI::App& cmd, std::string& path) {
  cmd.add_option("--scene", path, "scene JSON file (default: the built-in default scene)")->type_name("FILE");
}

void add_group_flag(CLI::App& cmd, std::string& ids) {
  cmd.add_option("--group", ids, "ids of the objects to grasp (default: every object)")->type_name("ID,ID,...");
}

std::vector<std::size_t> group_of(const model::Scene& scene, const std::string& group_flag) {
  if (group_flag.empty()) return io::resolve_group(scene, {}, "--group");
  return io::resolve_group(scene, io::parse_id_list(group_flag, "--group"), "--group");
}

void add_overlap_flags(CLI::App& cmd, ObservationFlags& f) {
  cmd.add_option("--overlap-tolerance", f.overlap_tolerance,
                 "objects of the scene may overlap by up to this (m) and are then moved apart by the smallest "
                 "translation (default: from --pose-sigma, else " +
                     format_number(model::ObservationOptions{}.overlap_tolerance_m) +
                     " m, for 1 mm / 1 degree camera error)")
      ->type_name("M");
  cmd.add_flag("--strict", f.strict, "refuse any overlap beyond 1 um instead of separating objects");
}

void add_pose_sigma_flag(CLI::App& cmd, std::string& text) {
  cmd.add_option("--pose-sigma", text,
                 "standard deviation of the observed poses' error: of x and y (m), and of yaw (rad)")
      ->type_name("SXY,STH");
}

void add_landing_risk_flag(CLI::App& cmd, double& limit) {
  cmd.add_option("--landing-risk", limit,
                 "when poses are uncertain (--pose-sigma, or objects' own pose sigmas), skip candidates whose open "
                 "jaws land on an object with a larger probability (1: none skipped)")
      ->check(CLI::Range(0.0, 1.0))
      ->type_name("P")
      ->capture_default_str();
}

std::optional<model::PoseSigma> pose_sigma_of(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    throw InputError("--pose-sigma", {}, "must be SXY,STH (m, rad), e.g. 0.001,0.0175; got \"" + text + "\"");
  }
  const model::PoseSigma sigma{io::parse_double(std::string_view(text).substr(0, comma), "--pose-sigma"),
                               io::parse_double(std::string_view(text).substr(comma + 1), "--pose-sigma")};
  model::validate_pose_sigma(sigma, "--pose-sigma");
  return sigma;
}

model::ObservationOptions observation_options(const ObservationFlags& f) {
  model::ObservationOptions o;
  if (!f.overlap_tolerance.empty()) {
    o.overlap_tolerance_m = io::parse_double(f.overlap_tolerance, "--overlap-tolerance");
    o.object_sigmas = false;  // the tolerance given holds for every pair
    if (o.overlap_tolerance_m < 0.0 || o.overlap_tolerance_m > model::kMaxOverlapTolerance) {
      throw InputError("--overlap-tolerance", {},
                       "must be a length in [0, " + format_number(model::kMaxOverlapTolerance) + "] m, got " +
                           f.overlap_tolerance);
    }
  } else if (const auto sigma = pose_sigma_of(f.pose_sigma)) {
    o.overlap_tolerance_m = model::overlap_tolerance_for(*sigma);
    o.pose_sigma = *sigma;
  }
  return o;
}

void add_candidate_flags(CLI::App& cmd, CandidateFlags& f) {
  cmd.add_option("--positions", f.positions, "N_p: position samples (grid cells or random points)")
      ->check(CLI::Range(std::size_t{1}, grasp::kMaxPositions))
      ->capture_default_str();
  cmd.add_option("--orientations", f.orientations, "N_theta: orientations evenly over [0, pi)")
      ->check(CLI::Range(std::size_t{1}, grasp::kMaxOrientations))
      ->capture_default_str();
  cmd.add_option("--scheme", f.scheme, "position samples: grid (the paper's) or random")
      ->check(CLI::IsMember({"grid", "random"}))
      ->capture_default_str();
  cmd.add_option("--seed", f.seed, "seed of every random choice (a non-negative integer)")->capture_default_str();
}

grasp::CandidateOptions candidate_options(const CandidateFlags& f) {
  grasp::CandidateOptions o;
  o.scheme = f.scheme == "random" ? grasp::PositionScheme::random : grasp::PositionScheme::grid;
  o.num_positions = f.positions;
  o.num_orientations = f.orientations;
  o.seed = io::parse_uint(f.seed, "--seed");
  return o;
}

void add_ranking_flag(CLI::App& cmd, std::string& text, const std::string& what) {
  cmd.add_option("--ranking", text, "the order candidates are simulated in: " + what)
      ->check(CLI::IsMember({"area", "predicted"}))
      ->capture_default_str();
}

void add_physics_flags(CLI::App& cmd, PhysicsFlags& f) {
  cmd.add_option("--physics", f.preset,
                 "physics settings: mog (mog's model, docs/physics.md) or reference (the paper's released "
                 "script: 2 kg objects, 1 ms Euler steps, 3 s of closing, the gap criterion); the other physics "
                 "flags override the preset")
      ->type_name("PRESET")
      ->check(CLI::Validator(
          [](const std::string& v) {
            return physics::physics_preset(v) ? std::string() : "must be mog or reference, got \"" + v + "\"";
          },
          "mog|reference"))
      ->capture_default_str();
  cmd.add_option("--criterion", f.criterion,
                 "what a successful simulated grasp is: lift (close near-frictionless, then lift every group "
                 "object), gap (the paper's released code), lift-frictionless (default: the preset's, lift for "
                 "mog, gap for reference)")
      ->check(CLI::IsMember({"lift", "gap", "lift-frictionless"}));
  cmd.add_option("--object-model", f.object_model,
                 "objects as solid prisms or hollow frames of 1 mm walls (the released script's model) "
                 "(default: the preset's)")
      ->check(CLI::IsMember({"solid", "hollow"}));
}

physics::PhysicsOptions physics_options(const PhysicsFlags& f) {
  const std::optional<physics::PhysicsOptions> preset = physics::physics_preset(f.preset);
  if (!preset) throw InputError("--physics", {}, "must be mog or reference, got \"" + f.preset + "\"");
  physics::PhysicsOptions o = *preset;
  if (!f.criterion.empty()) o.criterion = *physics::parse_criterion(f.criterion);
  if (!f.object_model.empty()) o.hollow_objects = f.object_model == "hollow";
  return o;
}

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"mog: multi-object push-grasp planning for convex objects in the plane.\n"
               "Every command prints JSON on stdout; errors go to stderr with exit code 2.",
               "mog"};
  app.require_subcommand(1);
  app.fallthrough();
  app.set_version_flag("--version", kVersionLine);
  Context ctx;
  ctx.out = &out;
  ctx.err = &err;
  app.add_option("--library", ctx.library_files,
                 "extra object library file(s) (JSON, same format as data/objects/paper_objects.json)")
      ->type_name("FILE");
  Action action;
  add_objects_command(app, ctx, action);
  add_scene_command(app, ctx, action);
  add_render_command(app, ctx, action);
  add_check_command(app, ctx, action);
  add_candidates_command(app, ctx, action);
  add_plan_command(app, ctx, action);
  add_next_command(app, ctx, action);
  add_pick_command(app, ctx, action);
  add_experiment_command(app, ctx, action);
  add_demo_command(app, ctx, action);
  add_camera_command(app, ctx, action);
  add_perceive_command(app, ctx, action);
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      out << app.help();
      return kExitOk;
    } catch (const CLI::CallForAllHelp&) {
      out << app.help("", CLI::AppFormatMode::All);
      return kExitOk;
    } catch (const CLI::CallForVersion&) {
      out << kVersionLine << '\n';
      return kExitOk;
    } catch (const CLI::ParseError& e) {
      // CLI11 says "A subcommand is required" for a misspelt command: name it instead.
      for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--library") {
          ++i;
          continue;
        }
        if (a.empty() || a[0] == '-') continue;
        std::string names;
        bool known = false;
        for (const CLI::App* sub : app.get_subcommands({})) {
          names += (names.empty() ? "" : ", ") + sub->get_name();
          known = known || sub->check_name(a);
        }
        if (!known) {
          err << "mog: unknown command \"" << a << "\" (commands: " << names << ")\n";
          return kExitInput;
        }
        break;
      }
      err << "mog: " << e.what() << "\n";
      err << "Run with --help for usage.\n";
      return kExitInput;
    }
    if (action) action();
    return kExitOk;
  } catch (const InputError& e) {
    err << "mog: error: " << e.what() << '\n';
    return kExitInput;
  } catch (const physics::RenderError& e) {
    err << "mog: error: " << e.what() << '\n';
    return kExitUnavailable;
  } catch (const std::bad_alloc&) {
    err << "mog: error: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    err << "mog: internal error: " << e.what() << '\n';
    return kExitInternal;
  }
}

}  // namespace mog::cli
