#pragma once
// The flags of an experiment's outputs and of its run on the scene runner (--shard,
// --results), and running a scene-indexed experiment as they say.

#include <cstddef>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "context.hpp"
#include "mog/experiments/registry.hpp"
#include "mog/experiments/scene_runner.hpp"

namespace mog::cli {

/// Where an experiment's outputs go, for runs and merges alike.
struct OutputFlags {
  std::string out;   ///< --out FILE.json
  std::string csv;   ///< --csv FILE.csv
  std::string plot;  ///< --plot FILE.svg
  bool quiet = false;
};
/// --out, --csv, --plot, --quiet.
void add_output_flags(CLI::App& cmd, OutputFlags& flags);
/// Refuses unwritable outputs before hours of work, without writing anything yet.
void check_outputs(const OutputFlags& flags);
/// Writes --out, --csv and --plot of `outputs` and prints their summary.
void write_outputs(const Context& ctx, const OutputFlags& flags, const experiments::ExperimentOutputs& outputs);
/// A line of progress on ctx.err every 10 `unit` and at the end; none when `quiet`.
std::function<void(std::size_t, std::size_t)> progress_of(const Context& ctx, bool quiet, const char* unit = "scenes");

/// How a scene-indexed experiment runs: whole or one shard, into a results folder or not.
struct RunFlags {
  std::string shard = "0/1";
  std::string results;
  OutputFlags outputs;
};
/// --shard I/N, --results DIR and the output flags.
void add_run_flags(CLI::App& cmd, RunFlags& flags);

/// Runs a scene-indexed experiment (experiments/scene_runner.hpp) as the flags say: the
/// whole of it, printing its summary and writing --out, --csv, --plot; or one shard into
/// its --results folder, printing what it ran. Its outputs come from the experiment's
/// entry in experiments/registry.hpp, so `mog experiment merge` needs no code of its own.
/// Returns the run: every scene's records (of the shard).
experiments::SceneRun run_scene_experiment(const Context& ctx, const RunFlags& flags,
                                           const experiments::SceneExperiment& experiment);

}  // namespace mog::cli
