#include "run_flags.hpp"

#include <ostream>
#include <stdexcept>
#include <utility>

#include "mog/io/file_io.hpp"
#include "mog/io/json_write.hpp"
#include "mog/model/input_error.hpp"

namespace mog::cli {

std::function<void(std::size_t, std::size_t)> progress_of(const Context& ctx, bool quiet, const char* unit) {
  if (quiet) return {};
  return [err = ctx.err, unit](std::size_t done, std::size_t total) {
    if (done % 10 == 0 || done == total) {
      *err << "experiment: " << done << "/" << total << " " << unit << "\r" << std::flush;
    }
  };
}

void check_outputs(const OutputFlags& f) {
  for (const std::string* file : {&f.out, &f.csv, &f.plot}) {
    if (!file->empty()) io::ensure_writable_file(*file);
  }
}

void write_outputs(const Context& ctx, const OutputFlags& f, const experiments::ExperimentOutputs& o) {
  if (!f.out.empty()) io::write_file_atomic(f.out, io::to_pretty_json(o.document));
  if (!f.csv.empty()) io::write_file_atomic(f.csv, o.csv);
  if (!f.plot.empty()) io::write_file_atomic(f.plot, o.plot_svg);
  ctx.print(o.summary);
}

void add_output_flags(CLI::App& cmd, OutputFlags& f) {
  cmd.add_option("--out", f.out, "also write the results as JSON")->type_name("FILE.json");
  cmd.add_option("--csv", f.csv, "also write every record as CSV")->type_name("FILE.csv");
  cmd.add_option("--plot", f.plot, "also draw the paper's figure as SVG")->type_name("FILE.svg");
  cmd.add_flag("--quiet", f.quiet, "no progress on stderr");
}

void add_run_flags(CLI::App& cmd, RunFlags& f) {
  cmd.add_option("--shard", f.shard,
                 "run only shard I of N (0-based): the scenes whose index is I modulo N; needs --results when N > 1")
      ->type_name("I/N")
      ->capture_default_str();
  cmd.add_option("--results", f.results,
                 "append each finished scene's records to this folder and skip the scenes already there (resume)")
      ->type_name("DIR");
  add_output_flags(cmd, f.outputs);
}

experiments::SceneRun run_scene_experiment(const Context& ctx, const RunFlags& f, const experiments::SceneExperiment& e) {
  const experiments::Shard shard = experiments::parse_shard(f.shard, "--shard");
  if (shard.count > 1) {
    if (f.results.empty()) {
      throw InputError("--shard", {}, "a shard's records are kept for the merge: add --results DIR (one folder per shard)");
    }
    const std::pair<const std::string*, const char*> outputs[] = {
        {&f.outputs.out, "--out"}, {&f.outputs.csv, "--csv"}, {&f.outputs.plot, "--plot"}};
    for (const auto& [file, flag] : outputs) {
      if (!file->empty()) {
        throw InputError(flag, {}, "a shard has no outputs of its own: run `mog experiment merge DIR... " +
                                       std::string(flag) + " FILE` on the shards' folders");
      }
    }
  }
  check_outputs(f.outputs);
  experiments::SceneRun run = experiments::run_scenes(e, {shard, f.results, progress_of(ctx, f.outputs.quiet)});
  if (!f.outputs.quiet) {
    *ctx.err << '\n';
    if (run.resumed > 0) *ctx.err << "experiment: " << run.resumed << " scene(s) were already in " << f.results << '\n';
  }
  if (shard.count > 1) {
    io::Json status = io::Json::object();
    status["experiment"] = e.name;
    status["shard"] = experiments::to_string(shard);
    status["results"] = f.results;
    status["scenes"] = run.scenes.size();
    status["resumed"] = run.resumed;
    status["run"] = run.scenes.size() - run.resumed;
    ctx.print(status);
    return run;
  }
  const experiments::ExperimentKind* kind = experiments::find_experiment_kind(e.name);
  if (kind == nullptr) throw std::logic_error("experiment \"" + e.name + "\" is missing from experiments/registry.cpp");
  write_outputs(ctx, f.outputs, kind->outputs(e.options, run.scenes));
  return run;
}

}  // namespace mog::cli
