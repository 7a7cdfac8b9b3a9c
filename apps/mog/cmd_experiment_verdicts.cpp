// mog experiment verdicts: the reference set of physics verdicts, recorded or re-simulated
// and compared; mog experiment scenes: the protocol scenes as scene files.

#include <functional>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mog/experiments/protocol.hpp"
#include "mog/experiments/verdict_reference.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/json_write.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::cli {

namespace {

struct VerdictSetFlags {
  std::string objects = "2,3,4,5,6,7";
  std::size_t combinations = 20;
  std::size_t scenes = 10;
  std::string seed = "2022";
  std::size_t threads = 1;
  std::string out;
  std::string plot;
  bool quiet = false;
  CandidateFlags candidates;
  PhysicsFlags physics;
};

// the flags of the set of scenes and their checks.
void add_common_flags(CLI::App& cmd, VerdictSetFlags& f) {
  cmd.add_option("--objects", f.objects, "object counts (2-7)")->capture_default_str();
  cmd.add_option("--combinations", f.combinations, "shape draws per object count (the paper: 20)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd.add_option("--scenes", f.scenes, "placements per draw (the paper: 10)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd.add_option("--seed", f.seed, "seed of the scenes and random orders")->capture_default_str();
  cmd.add_option("--threads", f.threads, "simulations at once")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
      ->capture_default_str();
  cmd.add_option("--out", f.out, "also write the results as JSON")->type_name("FILE.json");
  cmd.add_option("--plot", f.plot, "also draw the paper's figure as SVG")->type_name("FILE.svg");
  cmd.add_flag("--quiet", f.quiet, "no progress on stderr");
  add_physics_flags(cmd, f.physics);
}

std::function<void(std::size_t, std::size_t)> progress_of(const std::shared_ptr<VerdictSetFlags>& f,
                                                          const char* unit = "scenes") {
  return [f, unit](std::size_t done, std::size_t total) {
    if (!f->quiet && (done % 10 == 0 || done == total)) {
      std::cerr << "experiment: " << done << "/" << total << " " << unit << "\r" << std::flush;
    }
  };
}

struct VerdictFlags {
  std::string record;
  std::string compare;
  std::size_t every = 1;
};

struct SceneFlags {
  std::string objects = "2,3,4,5,6,7";
  std::size_t combinations = 20;
  std::size_t scenes = 10;
  std::string seed = "2022";
  std::string out;
};

}  // namespace

// mog experiment verdicts: record the reference set, or re-simulate it and compare.
void add_verdicts_command(CLI::App& exp, Context& ctx, Action& action) {
  CLI::App* cmd = exp.add_subcommand(
      "verdicts",
      "The reference set of physics verdicts: --record simulates protocol checks and writes them (JSON lines); "
      "--compare re-simulates a recorded set and prints the agreement");
  auto f = std::make_shared<VerdictSetFlags>();
  f->combinations = 10;
  f->scenes = 4;
  auto v = std::make_shared<VerdictFlags>();
  CLI::Option* record = cmd->add_option("--record", v->record, "simulate the checks and write the set")->type_name("FILE.jsonl");
  CLI::Option* compare =
      cmd->add_option("--compare", v->compare, "re-simulate a recorded set and compare")->type_name("FILE.jsonl");
  record->excludes(compare);
  cmd->add_option("--every", v->every, "--compare: only the checks of every K-th scene of each object count")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}))
      ->capture_default_str();
  add_common_flags(*cmd, *f);
  cmd->callback([&ctx, &action, f, v] {
    action = [&ctx, f, v] {
      if (v->record.empty() == v->compare.empty()) throw InputError("--record", {}, "give one of --record FILE and --compare FILE");
      if (!f->plot.empty()) throw InputError("--plot", {}, "verdicts draws no figure");
      if (!f->out.empty()) io::ensure_writable_file(f->out);
      const model::ObjectLibrary lib = ctx.library();
      io::Json j;
      if (!v->record.empty()) {
        io::ensure_writable_file(v->record);
        experiments::VerdictReferenceOptions o;
        set_protocol_options(o, *f);
        const experiments::VerdictReference ref = experiments::record_verdict_reference(o, lib, progress_of(f, "checks"));
        if (!f->quiet) std::cerr << '\n';
        io::write_file_atomic(v->record, experiments::verdict_reference_to_jsonl(ref));
        j = experiments::verdict_reference_summary_to_json(ref);
        j["recorded"] = v->record;
      } else {
        const experiments::VerdictReference ref =
            experiments::parse_verdict_reference(io::read_text_file(v->compare), v->compare, lib);
        const std::vector<std::size_t> subset = experiments::verdict_subset(ref, v->every);
        // the recorded criterion applies; the other physics options are the defaults.
        const std::vector<experiments::CheckOutcome> now =
            experiments::replay_verdicts(ref, subset, physics::PhysicsOptions{}, f->threads, progress_of(f, "checks"));
        if (!f->quiet) std::cerr << '\n';
        j = io::Json::object();
        j["compared"] = v->compare;
        j["every"] = v->every;
        j.update(experiments::verdict_comparison_to_json(ref, experiments::compare_verdicts(ref, subset, now)));
      }
      if (!f->out.empty()) io::write_file_atomic(f->out, io::to_pretty_json(j));
      ctx.print(j);
    };
  });
}

// mog experiment scenes: the protocol scenes the experiments use, one scene file each.
void add_scenes_command(CLI::App& exp, Context& ctx, Action& action) {
  CLI::App* cmd = exp.add_subcommand(
      "scenes", "Write the protocol scenes of the experiments (sec. 7.2) as scene files, DIR/n<N>_<index>.json");
  auto f = std::make_shared<SceneFlags>();
  cmd->add_option("--out", f->out, "folder to write into (created if missing)")->required()->type_name("DIR");
  cmd->add_option("--objects", f->objects, "object counts (2-7)")->capture_default_str();
  cmd->add_option("--combinations", f->combinations, "shape draws per object count (the paper: 20)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd->add_option("--scenes", f->scenes, "placements per draw (the paper: 10)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd->add_option("--seed", f->seed, "seed of the scenes: count N uses seed + N, as the experiments")->capture_default_str();
  cmd->callback([&ctx, &action, f] {
    action = [&ctx, f] {
      const std::vector<std::size_t> counts = parse_object_counts(f->objects);
      const std::uint64_t seed = io::parse_uint(f->seed, "--seed");
      const model::ObjectLibrary lib = ctx.library();
      io::ensure_writable_directory(f->out);
      io::Json files = io::Json::array();
      for (const std::size_t n : counts) {
        const std::vector<model::Scene> scenes = experiments::protocol_scenes(n, f->combinations, f->scenes, seed + n, lib);
        for (std::size_t k = 0; k < scenes.size(); ++k) {
          const std::string path = f->out + "/n" + std::to_string(n) + "_" + std::to_string(k) + ".json";
          io::write_file_atomic(path, io::to_pretty_json(io::scene_to_json(scenes[k])));
          files.push_back({{"objects", n}, {"scene", k}, {"file", path}});
        }
      }
      ctx.print(io::Json{{"directory", f->out}, {"files", std::move(files)}});
    };
  });
}


}  // namespace mog::cli
