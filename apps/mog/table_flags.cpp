#include "table_flags.hpp"

namespace mog::cli {

void add_paper_table_flags(CLI::App& cmd, std::size_t& tables, experiments::PaperTableOptions& table,
                           const std::string& tables_help, const std::string& layout_help) {
  cmd.add_option("--tables", tables, tables_help)->check(CLI::Range(std::size_t{1}, std::size_t{100000}))->capture_default_str();
  cmd.add_option("--objects", table.objects, "objects per table (the paper: 33)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{33}))
      ->capture_default_str();
  cmd.add_option_function<std::string>(
         "--layout",
         [&table](const std::string& v) {
           table.layout = v == "rows" ? experiments::ClusterLayout::rows : experiments::ClusterLayout::scatter;
         },
         layout_help)
      ->check(CLI::IsMember({"rows", "scatter"}))
      ->default_str(table.layout == experiments::ClusterLayout::rows ? "rows" : "scatter");
}

}  // namespace mog::cli
