#include "cli.hpp"

#include <exception>
#include <iostream>
#include <new>

#include "commands.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/json_write.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::cli {

model::ObjectLibrary Context::library() const { return io::load_library(library_files); }

model::Scene Context::scene(const std::string& path, const model::ObjectLibrary& lib) const {
  if (path.empty()) return io::parse_scene(io::default_scene_text(), "<default scene>", lib);
  return io::load_scene(path, lib);
}

void Context::print(const io::Json& result) const {
  *out << io::to_pretty_json(result);
  out->flush();
}

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"mog: multi-object push-grasp planning for convex objects in the plane.\n"
               "Every command prints JSON on stdout; errors go to stderr with exit code 2.",
               "mog"};
  app.require_subcommand(1);
  app.fallthrough();
  app.set_version_flag("--version", "mog 0.1.0");
  Context ctx;
  ctx.out = &out;
  app.add_option("--library", ctx.library_files,
                 "extra object library file(s) (JSON, same format as data/objects/paper_objects.json)")
      ->type_name("FILE");
  Action action;
  add_objects_command(app, ctx, action);
  add_scene_command(app, ctx, action);
  add_render_command(app, ctx, action);
  add_demo_command(app, ctx, action);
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
      out << "mog 0.1.0\n";
      return kExitOk;
    } catch (const CLI::ParseError& e) {
      err << "mog: " << e.what() << "\n";
      err << "Run with --help for usage.\n";
      return kExitInput;
    }
    if (action) action();
    return kExitOk;
  } catch (const InputError& e) {
    err << "mog: error: " << e.what() << '\n';
    return kExitInput;
  } catch (const std::bad_alloc&) {
    err << "mog: error: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    err << "mog: internal error: " << e.what() << '\n';
    return kExitInternal;
  }
}

}  // namespace mog::cli
