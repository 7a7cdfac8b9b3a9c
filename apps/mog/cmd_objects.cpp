// mog objects: the object library as a JSON array of shapes.

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "mog/io/library_json.hpp"

namespace mog::cli {

void add_objects_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand("objects", "Print the object library (built-in plus --library files)");
  on_parsed(*cmd, action, [&ctx] {
    const model::ObjectLibrary lib = ctx.library();
    io::Json shapes = io::Json::array();
    for (const model::ObjectShape& s : lib.shapes()) shapes.push_back(io::shape_to_json(s));
    ctx.print(shapes);
  });
}

}  // namespace mog::cli
