#pragma once
// Experiments whose unit of work is a scene index, run by one mechanism: split into
// shards (--shard I/N), resumed from a results folder (--results DIR) and merged
// (mog experiment merge). An experiment plugs in by describing itself as a
// SceneExperiment (its options as JSON, its number of scenes, the records of one scene
// as a JSON value) and by computing its outputs from the records of all scenes
// (experiments/registry.hpp). See docs/experiments.md, "Shards, resume and merge".

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mog/io/json_read.hpp"
#include "mog/io/results_folder.hpp"

namespace mog::experiments {

using io::SceneRecords;

/// Most shards an experiment is split into.
inline constexpr std::size_t kMaxShards = 100000;

/// Shard `index` of `count` (0-based): the scenes s with s mod count == index. Dealing
/// scenes out in turn, rather than in blocks, gives every shard the same mix of object
/// counts, so shards of an experiment take about equally long.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
  [[nodiscard]] bool contains(std::size_t scene) const { return scene % count == index; }
  /// How many of scenes 0 .. scenes-1 the shard has.
  [[nodiscard]] std::size_t size(std::size_t scenes) const {
    return index < scenes ? (scenes - index + count - 1) / count : 0;
  }
};

/// "I/N" with 0 <= I < N <= kMaxShards, e.g. "0/4" (Slurm's SLURM_ARRAY_TASK_ID and
/// SLURM_ARRAY_TASK_COUNT of an array 0-(N-1)). Throws InputError naming `flag`.
Shard parse_shard(std::string_view text, const std::string& flag);

/// "I/N".
std::string to_string(const Shard& shard);

/// An experiment as the runner sees it.
struct SceneExperiment {
  std::string name;      ///< e.g. "conditions": names its outputs in the registry
  /// Every option that decides the records (seeds, sizes, physics, a fingerprint of the
  /// object library), but not thread counts, which change no result. Recorded in a
  /// results folder and compared on resume and merge.
  io::Json options;
  std::size_t scenes = 0;  ///< scene indices 0 .. scenes-1
  /// The records of one scene, any JSON value. Must depend on the options and the scene
  /// index only (not on which other scenes run, or in which order), so that shards add up
  /// to the whole run. Called from one thread, in increasing scene order; the scene's own
  /// work may use threads.
  std::function<io::Json(std::size_t scene)> run_scene;
};

/// How to run a SceneExperiment.
struct SceneRunOptions {
  Shard shard;
  /// With a folder: each finished scene's records are appended to it as the scene
  /// finishes, and scenes already there are not run again. Empty: nothing is written.
  std::string results_dir;
  /// Called after each scene run (may be empty) with the shard's scenes done so far,
  /// resumed ones included, and the shard's total.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// What a run produced.
struct SceneRun {
  std::vector<SceneRecords> scenes;  ///< every scene of the shard, in scene order
  std::size_t resumed = 0;           ///< of them, finished by earlier runs into the folder
};

/// Runs the shard's scenes that the results folder does not hold yet. Throws InputError
/// when the folder holds results of another experiment or other options, or another run
/// is writing it (io::ResultsWriter::open).
SceneRun run_scenes(const SceneExperiment& experiment, const SceneRunOptions& options);

/// The records of several results folders together.
struct MergedResults {
  io::ResultsHeader header;
  std::vector<SceneRecords> scenes;   ///< in scene order
  std::vector<std::size_t> missing;   ///< scene indices no folder holds
};

/// Reads and combines results folders (the shards of one run). Throws InputError when a
/// folder is not a results folder, when folders differ in experiment, scenes or options
/// (naming both folders and the fields), when a folder is given twice, or when a scene is
/// in two folders (naming the scenes and the folders).
MergedResults merge_results(std::span<const std::string> dirs);

/// Scene indices as ranges for messages, e.g. "0-4, 7, 9-11", at most `max_ranges` of
/// them and then "and N more".
std::string scene_ranges(std::span<const std::size_t> scenes, std::size_t max_ranges = 10);

}  // namespace mog::experiments
