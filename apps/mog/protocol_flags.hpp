#pragma once
// The flags of a run over the paper's protocol scenes (experiments::ProtocolRun), bound
// to its fields: --help shows the defaults of the experiment's own options struct.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mog/experiments/protocol_run.hpp"

namespace mog::cli {

/// --objects, --combinations, --scenes and --seed (`seed_help` its help): which scenes.
void add_protocol_scene_flags(CLI::App& cmd, experiments::ProtocolRun& run, const std::string& seed_help);
/// The scene flags (--seed: of the scenes and random orders) and --threads.
void add_protocol_run_flags(CLI::App& cmd, experiments::ProtocolRun& run);
/// --objects of the protocol experiments: object counts 2 to 7, "2,3,4". Throws InputError.
std::vector<std::size_t> parse_object_counts(const std::string& text);

}  // namespace mog::cli
