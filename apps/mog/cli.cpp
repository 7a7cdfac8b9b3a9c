#include "cli.hpp"

#include <exception>
#include <new>
#include <ostream>
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "mog/model/input_error.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace mog::cli {

namespace {
// MOG_VERSION is CMake's project(VERSION), defined by apps/CMakeLists.txt.
constexpr const char* kVersionLine = "mog " MOG_VERSION;
}  // namespace

void on_parsed(CLI::App& cmd, Action& action, Action run) {
  cmd.callback([&action, run = std::move(run)] { action = run; });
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
  using AddCommand = void (*)(CLI::App&, Context&, Action&);
  for (const AddCommand add :
       {add_objects_command, add_scene_command, add_render_command, add_check_command, add_candidates_command,
        add_plan_command, add_next_command, add_pick_command, add_experiment_command, add_demo_command,
        add_camera_command, add_perceive_command}) {
    add(app, ctx, action);
  }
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
