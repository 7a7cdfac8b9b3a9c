// mog scene generate: scenes of the paper's experiments as scene files: a picking table
// (sec. 7.4) or a protocol row (sec. 7.2).

#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "mog/experiments/paper_table.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/json_write.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::cli {

namespace {

struct GenerateFlags {
  std::string preset;
  std::string seed = "0";
  std::size_t objects = 0;  // 0: the preset's default
  std::string out;
  std::string layout = "rows";
  std::size_t clusters = 0;
};

}  // namespace

void add_scene_generate_command(CLI::App& scene, Context& ctx, Action& action) {
  CLI::App* cmd = scene.add_subcommand("generate", "Generate a scene of the paper's experiments (JSON on stdout, or --out)");
  auto f = std::make_shared<GenerateFlags>();
  cmd->add_option("--preset", f->preset,
                  "paper-table: the paper's 33 objects in clusters on the picking cell's table (sec. 7.4); "
                  "paper-group: a row of 2-7 objects of the protocol of sec. 7.2")
      ->required()
      ->check(CLI::IsMember({"paper-table", "paper-group"}));
  cmd->add_option("--seed", f->seed, "seed of the placement (a non-negative integer)")->capture_default_str();
  cmd->add_option("--objects", f->objects, "objects: 1-33 for paper-table (default 33), 2-7 for paper-group (default 3)");
  cmd->add_option("--layout", f->layout,
                  "paper-table: rows (each cluster a row of side-by-side objects, as in sec. 7.2), scatter (at "
                  "random around each cluster's centre) or mixed (40 % of the clusters rows: tables like the paper's)")
      ->check(CLI::IsMember({"rows", "scatter", "mixed"}))
      ->capture_default_str();
  cmd->add_option("--clusters", f->clusters, "paper-table: clusters (default: one per 4.5 objects)");
  cmd->add_option("--out", f->out, "write the scene to this file instead of standard output")->type_name("FILE.json");
  on_parsed(*cmd, action, [&ctx, f] {
    const std::uint64_t seed = io::parse_uint(f->seed, "--seed");
    const model::ObjectLibrary lib = ctx.library();
    const bool table = f->preset == "paper-table";
    const std::size_t n = f->objects != 0 ? f->objects : (table ? 33 : 3);
    if (table && n > 33) throw InputError("--objects", {}, "a paper-table holds 1 to 33 objects, got " + std::to_string(n));
    if (!table && (n < 2 || n > 7)) {
      throw InputError("--objects", {}, "a paper-group holds 2 to 7 objects, got " + std::to_string(n));
    }
    if (!f->out.empty()) io::ensure_writable_file(f->out);
    experiments::PaperTableOptions options;
    options.objects = n;
    options.layout = *experiments::parse_cluster_layout(f->layout);
    if (f->clusters > n) throw InputError("--clusters", {}, "at most one cluster per object, got " + std::to_string(f->clusters));
    options.clusters = f->clusters;
    const model::Scene s = table ? experiments::paper_table(lib, seed, options) : experiments::paper_group(lib, n, seed);
    io::Json j = io::Json::object();
    j["name"] = f->preset + " seed " + std::to_string(seed);
    j["description"] = table ? std::to_string(n) + " of the paper's objects in clusters on the 0.7 x 0.5 m picking table"
                             : std::to_string(n) + " objects in a row, as in the protocol of sec. 7.2";
    const io::Json body = io::scene_to_json(s);
    for (const auto& [key, value] : body.items()) j[key] = value;
    if (f->out.empty()) {
      ctx.print(j);
    } else {
      io::write_file_atomic(f->out, io::to_pretty_json(j));
      ctx.print(io::Json{{"out", f->out}, {"objects", s.size()}, {"name", j["name"]}});
    }
  });
}

}  // namespace mog::cli
