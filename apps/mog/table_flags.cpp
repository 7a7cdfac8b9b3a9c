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
         [&table](const std::string& v) { table.layout = *experiments::parse_cluster_layout(v); }, layout_help)
      ->check(CLI::IsMember({"rows", "scatter", "mixed"}))
      ->default_str(std::string(experiments::to_string(table.layout)));
  cmd.add_option("--row-share", table.row_share, "layout mixed: the share of clusters laid as rows")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
}

}  // namespace mog::cli
