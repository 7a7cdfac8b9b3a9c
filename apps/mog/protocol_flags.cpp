#include "protocol_flags.hpp"

#include "mog/io/parse_text.hpp"
#include "mog/model/input_error.hpp"

namespace mog::cli {

namespace {

// "2,3,4": the --objects text of `counts`.
std::string counts_text(const std::vector<std::size_t>& counts) {
  std::string text;
  for (const std::size_t n : counts) text += (text.empty() ? "" : ",") + std::to_string(n);
  return text;
}

}  // namespace

std::vector<std::size_t> parse_object_counts(const std::string& text) {
  std::vector<std::size_t> counts;
  for (const std::string& item : io::parse_id_list(text, "--objects")) {
    const std::uint64_t n = io::parse_uint(item, "--objects");
    if (n < 2 || n > 7) throw InputError("--objects", {}, "object counts must be 2 to 7, got " + item);
    counts.push_back(static_cast<std::size_t>(n));
  }
  return counts;
}

void add_protocol_scene_flags(CLI::App& cmd, experiments::ProtocolRun& run, const std::string& seed_help) {
  cmd.add_option_function<std::string>(
         "--objects", [&run](const std::string& v) { run.object_counts = parse_object_counts(v); },
         "object counts (2-7)")
      ->default_str(counts_text(run.object_counts));
  cmd.add_option("--combinations", run.combinations, "shape draws per object count (the paper: 20)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd.add_option("--scenes", run.scenes_per_combination, "placements per draw (the paper: 10)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd.add_option_function<std::string>(
         "--seed", [&run](const std::string& v) { run.seed = io::parse_uint(v, "--seed"); }, seed_help)
      ->default_str(std::to_string(run.seed));
}

void add_protocol_run_flags(CLI::App& cmd, experiments::ProtocolRun& run) {
  add_protocol_scene_flags(cmd, run, "seed of the scenes and random orders");
  cmd.add_option("--threads", run.threads, "simulations at once")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
      ->capture_default_str();
}

}  // namespace mog::cli
