#pragma once
// The flags of the generated paper tables an experiment runs on (experiment picking and
// perception), bound to experiments::PaperTableOptions: --tables, --objects, --layout.

#include <cstddef>
#include <string>

#include <CLI/CLI.hpp>

#include "mog/experiments/paper_table.hpp"

namespace mog::cli {

/// --tables into `tables` (`tables_help` its help), --objects and --layout into `table`
/// (`layout_help` the help of --layout).
void add_paper_table_flags(CLI::App& cmd, std::size_t& tables, experiments::PaperTableOptions& table,
                           const std::string& tables_help, const std::string& layout_help);

}  // namespace mog::cli
