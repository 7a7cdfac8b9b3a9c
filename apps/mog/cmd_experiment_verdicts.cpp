// mog experiment verdicts: the reference set of physics verdicts, recorded or re-simulated
// and compared; mog experiment scenes: the protocol scenes as scene files.

#include <array>
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "physics_flags.hpp"
#include "protocol_flags.hpp"
#include "run_flags.hpp"
#include "mog/experiments/verdict_reference.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/json_write.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::cli {

namespace {

struct VerdictFlags {
  experiments::VerdictReferenceOptions options;  ///< of --record
  std::string record;
  std::string compare;
  std::size_t every = 1;
  std::string out;
  bool quiet = false;
};

// the flags that draw and simulate a new set. --compare has none of them: it re-simulates
// the checks and scenes the set holds under mog's physics with the set's criterion
// (experiments::replay_verdicts), so that its agreement measures a change of the code.
constexpr std::array kRecordOnly{"--objects", "--combinations", "--scenes",     "--seed",
                                 "--physics", "--criterion",    "--object-model"};

void refuse_ignored_flags(const CLI::App& cmd, const VerdictFlags& f) {
  if (f.compare.empty()) {
    if (cmd.count("--every") > 0) throw InputError("--every", {}, "is for --compare: --record draws the checks of every scene");
    return;
  }
  for (const char* flag : kRecordOnly) {
    if (cmd.count(flag) > 0) {
      throw InputError(flag, {},
                       "is for --record: --compare re-simulates the checks and scenes the set holds, under mog's "
                       "physics with the criterion the set was recorded with");
    }
  }
}

struct SceneFlags {
  experiments::ProtocolRun run;
  std::string out;
};

}  // namespace

// mog experiment verdicts: record the reference set, or re-simulate it and compare.
void add_verdicts_command(CLI::App& exp, Context& ctx, Action& action) {
  CLI::App* cmd = exp.add_subcommand(
      "verdicts",
      "The reference set of physics verdicts: --record simulates protocol checks and writes them (JSON lines); "
      "--compare re-simulates a recorded set and prints the agreement");
  auto f = std::make_shared<VerdictFlags>();
  CLI::Option* record = cmd->add_option("--record", f->record, "simulate the checks and write the set")->type_name("FILE.jsonl");
  CLI::Option* compare =
      cmd->add_option("--compare", f->compare, "re-simulate a recorded set and compare")->type_name("FILE.jsonl");
  record->excludes(compare);
  cmd->add_option("--every", f->every, "--compare: only the checks of every K-th scene of each object count")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}))
      ->capture_default_str();
  add_protocol_run_flags(*cmd, f->options.run);
  cmd->add_option("--out", f->out, "also write the results as JSON")->type_name("FILE.json");
  cmd->add_flag("--quiet", f->quiet, "no progress on stderr");
  add_physics_flags(*cmd, f->options.run.physics);
  on_parsed(*cmd, action, [&ctx, cmd, f] {
    if (f->record.empty() == f->compare.empty()) throw InputError("--record", {}, "give one of --record FILE and --compare FILE");
    refuse_ignored_flags(*cmd, *f);
    if (!f->out.empty()) io::ensure_writable_file(f->out);
    const model::ObjectLibrary lib = ctx.library();
    const auto progress = progress_of(ctx, f->quiet, "checks");
    io::Json j;
    if (!f->record.empty()) {
      io::ensure_writable_file(f->record);
      const experiments::VerdictReference ref = experiments::record_verdict_reference(f->options, lib, progress);
      if (!f->quiet) *ctx.err << '\n';
      io::write_file_atomic(f->record, experiments::verdict_reference_to_jsonl(ref));
      j = experiments::verdict_reference_summary_to_json(ref);
      j["recorded"] = f->record;
    } else {
      const experiments::VerdictReference ref =
          experiments::parse_verdict_reference(io::read_text_file(f->compare), f->compare, lib);
      const std::vector<std::size_t> subset = experiments::verdict_subset(ref, f->every);
      // the recorded criterion applies; the other physics options are the defaults.
      const std::vector<experiments::CheckOutcome> now =
          experiments::replay_verdicts(ref, subset, physics::PhysicsOptions{}, f->options.run.threads, progress);
      if (!f->quiet) *ctx.err << '\n';
      j = io::Json::object();
      j["compared"] = f->compare;
      j["every"] = f->every;
      j.update(experiments::verdict_comparison_to_json(ref, experiments::compare_verdicts(ref, subset, now)));
    }
    if (!f->out.empty()) io::write_file_atomic(f->out, io::to_pretty_json(j));
    ctx.print(j);
  });
}

// mog experiment scenes: the protocol scenes the experiments use, one scene file each.
void add_scenes_command(CLI::App& exp, Context& ctx, Action& action) {
  CLI::App* cmd = exp.add_subcommand(
      "scenes", "Write the protocol scenes of the experiments (sec. 7.2) as scene files, DIR/n<N>_<index>.json");
  auto f = std::make_shared<SceneFlags>();
  cmd->add_option("--out", f->out, "folder to write into (created if missing)")->required()->type_name("DIR");
  add_protocol_scene_flags(*cmd, f->run, "seed of the scenes: count N uses seed + N, as the experiments");
  on_parsed(*cmd, action, [&ctx, f] {
    const model::ObjectLibrary lib = ctx.library();
    io::ensure_writable_directory(f->out);
    io::Json files = io::Json::array();
    for (const std::size_t n : f->run.object_counts) {
      const std::vector<model::Scene> scenes = experiments::protocol_scenes(f->run, n, lib);
      for (std::size_t k = 0; k < scenes.size(); ++k) {
        const std::string path = f->out + "/n" + std::to_string(n) + "_" + std::to_string(k) + ".json";
        io::write_file_atomic(path, io::to_pretty_json(io::scene_to_json(scenes[k])));
        files.push_back({{"objects", n}, {"scene", k}, {"file", path}});
      }
    }
    ctx.print(io::Json{{"directory", f->out}, {"files", std::move(files)}});
  });
}

}  // namespace mog::cli
