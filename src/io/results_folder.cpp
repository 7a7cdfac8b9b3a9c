#include "mog/io/results_folder.hpp"

#include <filesystem>
#include <set>

#include "mog/io/file_io.hpp"
#include "mog/io/json_write.hpp"
#include "mog/model/input_error.hpp"

namespace mog::io {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "mog results 1";

std::string in_dir(const std::string& dir, const char* name) { return (fs::path(dir) / name).string(); }

Json header_to_json(const ResultsHeader& h) {
  return Json{{"format", kFormat}, {"experiment", h.experiment}, {"scenes", h.scenes}, {"options", h.options}};
}

ResultsHeader read_header(const std::string& file) {
  const Json j = parse_json(read_text_file(file), file);
  try {
    require_object(j, {});
    reject_unknown_keys(j, {"format", "experiment", "scenes", "options"}, {});
    const std::string format = require_string(require_field(j, "format", {}), "format");
    if (format != kFormat) throw InputError({}, "format", "is \"" + format + "\", expected \"" + kFormat + "\"");
    ResultsHeader h;
    h.experiment = require_string(require_field(j, "experiment", {}), "experiment");
    h.scenes = static_cast<std::size_t>(require_uint(require_field(j, "scenes", {}), "scenes"));
    h.options = require_object(require_field(j, "options", {}), "options");
    return h;
  } catch (const InputError& e) {
    throw e.source().empty() ? e.with_source(file) : e;
  }
}

// the lines of a records file as scene records, checked against the header.
std::vector<SceneRecords> to_scenes(std::vector<Json> lines, const ResultsHeader& h, const std::string& file) {
  std::vector<SceneRecords> scenes;
  std::set<std::size_t> seen;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string source = file + " line " + std::to_string(i + 1);
    try {
      Json& line = lines[i];
      require_object(line, {});
      reject_unknown_keys(line, {"scene", "records"}, {});
      const std::uint64_t scene = require_uint(require_field(line, "scene", {}), "scene");
      if (scene >= h.scenes) {
        throw InputError({}, "scene", std::to_string(scene) + " is beyond the experiment's " + std::to_string(h.scenes) + " scenes");
      }
      if (!seen.insert(static_cast<std::size_t>(scene)).second) {
        throw InputError({}, "scene", std::to_string(scene) + " is recorded twice");
      }
      require_field(line, "records", {});
      scenes.push_back({static_cast<std::size_t>(scene), std::move(line["records"])});
    } catch (const InputError& e) {
      throw e.source().empty() ? e.with_source(source) : e;
    }
  }
  return scenes;
}

void differences(const Json& a, const Json& b, const std::string& path, std::size_t max,
                 std::vector<JsonDifference>& out) {
  if (out.size() >= max || a == b) return;
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (const Json* other = optional_field(b, key)) {
        differences(value, *other, path_key(path, key), max, out);
      } else if (out.size() < max) {
        out.push_back({path_key(path, key), brief(value), "(absent)"});
      }
    }
    for (const auto& [key, value] : b.items()) {
      if (!a.contains(key) && out.size() < max) out.push_back({path_key(path, key), "(absent)", brief(value)});
    }
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) differences(a[i], b[i], path_index(path, i), max, out);
    return;
  }
  out.push_back({path, brief(a), brief(b)});
}

}  // namespace

ResultsFolder read_results_folder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, {}, "is not a results folder: no such folder");
  const std::string header_file = in_dir(dir, kResultsHeaderFile);
  if (!fs::exists(header_file, ec)) {
    throw InputError(dir, {}, std::string("is not a results folder: it has no ") + kResultsHeaderFile);
  }
  ResultsFolder folder;
  folder.dir = dir;
  folder.header = read_header(header_file);
  const std::string records_file = in_dir(dir, kResultsRecordsFile);
  folder.scenes = to_scenes(read_json_lines(records_file).values, folder.header, records_file);
  return folder;
}

ResultsWriter ResultsWriter::open(const std::string& dir, const ResultsHeader& header) {
  ensure_writable_directory(dir);
  const std::string header_file = in_dir(dir, kResultsHeaderFile);
  const std::string records_file = in_dir(dir, kResultsRecordsFile);
  // the lock first: two runs starting on one new folder must not both write a header.
  std::vector<Json> lines;
  JsonLinesWriter log = JsonLinesWriter::open(records_file, &lines);
  std::error_code ec;
  if (fs::exists(header_file, ec)) {
    const ResultsHeader there = read_header(header_file);
    const std::vector<JsonDifference> diffs = json_differences(header_to_json(there), header_to_json(header));
    if (!diffs.empty()) {
      throw InputError(header_file, {},
                       "holds results of other options: " + describe_differences(diffs, dir, "this run") +
                           ". Run with the options recorded there, or give another --results folder");
    }
  } else {
    if (!lines.empty()) {
      throw InputError(dir, {}, std::string("has ") + kResultsRecordsFile + " but no " + kResultsHeaderFile +
                                    ": not a results folder mog wrote");
    }
    write_file_atomic(header_file, to_pretty_json(header_to_json(header)));
  }
  return ResultsWriter(std::move(log), to_scenes(std::move(lines), header, records_file));
}

void ResultsWriter::append(std::size_t scene, const Json& records) {
  log_.append(Json{{"scene", scene}, {"records", records}});
}

std::vector<JsonDifference> json_differences(const Json& a, const Json& b, std::size_t max) {
  std::vector<JsonDifference> out;
  differences(a, b, {}, max, out);
  return out;
}

std::string describe_differences(const std::vector<JsonDifference>& diffs, const std::string& a_name,
                                 const std::string& b_name) {
  std::string s;
  for (const JsonDifference& d : diffs) {
    if (!s.empty()) s += "; ";
    s.append(d.path.empty() ? std::string("the value") : d.path).append(": ").append(d.a).append(" in ").append(a_name);
    s.append(", ").append(d.b).append(" in ").append(b_name);
  }
  return s;
}

}  // namespace mog::io
