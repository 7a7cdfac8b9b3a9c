#pragma once
// Results folders of experiments whose unit of work is a scene index (see
// docs/experiments.md, "Shards, resume and merge"):
//   DIR/experiment.json  what the records depend on: the experiment's name, the options
//                        that decide its records and its number of scenes; written once,
//                        atomically, and compared by every later run and by merge;
//   DIR/records.jsonl    one line {"scene": I, "records": ...} per finished scene, appended
//                        as the scene finishes (JsonLinesWriter: a kill loses at most the
//                        scene in flight and never leaves a corrupt line behind).

#include <string>
#include <vector>

#include "mog/io/json_lines.hpp"
#include "mog/io/json_read.hpp"

namespace mog::io {

/// What a results folder holds results of.
struct ResultsHeader {
  std::string experiment;  ///< the experiment's name, e.g. "conditions"
  Json options;            ///< every option that decides the records (thread counts do not)
  std::size_t scenes = 0;  ///< the experiment's scene indices are 0 .. scenes-1
};

/// The records of one finished scene: any JSON value the experiment chooses.
struct SceneRecords {
  std::size_t scene = 0;
  Json records;
  bool operator==(const SceneRecords&) const = default;
};

/// A results folder as read: its header and its finished scenes, in the order they finished.
struct ResultsFolder {
  std::string dir;
  ResultsHeader header;
  std::vector<SceneRecords> scenes;
};

/// The file names inside a results folder.
inline constexpr const char* kResultsHeaderFile = "experiment.json";
inline constexpr const char* kResultsRecordsFile = "records.jsonl";

/// Reads a results folder without writing or locking it: a run may still be appending,
/// and its torn last line is a scene in flight, not a record. Throws InputError naming the
/// file, the line and the field when `dir` is not a results folder, or a record is
/// malformed, out of range or repeated.
ResultsFolder read_results_folder(const std::string& dir);

/// The one writer of a results folder. Movable, not copyable.
class ResultsWriter {
 public:
  /// Creates `dir` if needed and locks its records file (InputError when another run
  /// holds it). A folder without a header gets `header`; one with a header must hold the
  /// same one, or an InputError lists the differences. The scenes finished by earlier
  /// runs are read (finished()).
  static ResultsWriter open(const std::string& dir, const ResultsHeader& header);

  /// Scenes finished by earlier runs, in the order they finished.
  [[nodiscard]] const std::vector<SceneRecords>& finished() const { return finished_; }

  /// Appends one finished scene's records, durably, in one write.
  void append(std::size_t scene, const Json& records);

 private:
  ResultsWriter(JsonLinesWriter log, std::vector<SceneRecords> finished)
      : log_(std::move(log)), finished_(std::move(finished)) {}
  JsonLinesWriter log_;
  std::vector<SceneRecords> finished_;
};

/// One place where two JSON values differ: `path` like "options.physics.timestep_s"
/// (empty for the values themselves), and each side in brief (or "(absent)").
struct JsonDifference {
  std::string path;
  std::string a;
  std::string b;
};

/// The first `max` places where `a` and `b` differ, in key order of `a` then `b`.
std::vector<JsonDifference> json_differences(const Json& a, const Json& b, std::size_t max = 5);

/// "options.seed: 2022 in <a_name>, 7 in <b_name>; ..." for messages.
std::string describe_differences(const std::vector<JsonDifference>& diffs, const std::string& a_name,
                                 const std::string& b_name);

}  // namespace mog::io
