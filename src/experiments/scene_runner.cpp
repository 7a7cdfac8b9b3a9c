#include "mog/experiments/scene_runner.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>

#include "mog/io/parse_text.hpp"
#include "mog/model/input_error.hpp"

namespace mog::experiments {

Shard parse_shard(std::string_view text, const std::string& flag) {
  const std::size_t slash = text.find('/');
  const auto bad = [&](const std::string& why) {
    return InputError(flag, {}, "expected I/N with 0 <= I < N (e.g. 0/4), got \"" + std::string(text) + "\": " + why);
  };
  if (slash == std::string_view::npos) throw bad("no '/'");
  std::uint64_t index = 0, count = 0;
  try {
    index = io::parse_uint(text.substr(0, slash), flag);
    count = io::parse_uint(text.substr(slash + 1), flag);
  } catch (const InputError&) {
    throw bad("I and N must be non-negative integers");
  }
  if (count == 0 || count > kMaxShards) throw bad("N must be 1 to " + std::to_string(kMaxShards));
  if (index >= count) throw bad("I counts from 0, so it must be below N");
  return {static_cast<std::size_t>(index), static_cast<std::size_t>(count)};
}

std::string to_string(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

SceneRun run_scenes(const SceneExperiment& e, const SceneRunOptions& o) {
  std::optional<io::ResultsWriter> writer;
  std::map<std::size_t, io::Json> done;  // scene -> records, of this shard
  SceneRun run;
  if (!o.results_dir.empty()) {
    writer.emplace(io::ResultsWriter::open(o.results_dir, {e.name, e.options, e.scenes}));
    for (const SceneRecords& s : writer->finished()) {
      if (o.shard.contains(s.scene)) done.emplace(s.scene, s.records);
    }
    run.resumed = done.size();
  }
  const std::size_t total = o.shard.size(e.scenes);
  std::size_t finished = done.size();
  for (std::size_t scene = o.shard.index; scene < e.scenes; scene += o.shard.count) {
    if (done.contains(scene)) continue;
    io::Json records = e.run_scene(scene);
    if (writer) writer->append(scene, records);
    done.emplace(scene, std::move(records));
    ++finished;
    if (o.progress) o.progress(finished, total);
  }
  run.scenes.reserve(done.size());
  for (auto& [scene, records] : done) run.scenes.push_back({scene, std::move(records)});
  return run;
}

MergedResults merge_results(std::span<const std::string> dirs) {
  namespace fs = std::filesystem;
  if (dirs.empty()) throw InputError("merge", {}, "no results folders given");
  MergedResults merged;
  std::map<std::size_t, std::string> owner;  // scene -> folder
  std::vector<std::size_t> twice;
  std::string twice_example;
  std::map<std::string, std::string> canonical;  // canonical path -> as given
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    io::ResultsFolder f = io::read_results_folder(dirs[i]);
    std::error_code ec;
    const std::string key = fs::weakly_canonical(dirs[i], ec).string();
    if (const auto [it, fresh] = canonical.emplace(key, dirs[i]); !fresh) {
      throw InputError(dirs[i], {}, "is given twice (also as " + it->second + ")");
    }
    const io::Json here{{"experiment", f.header.experiment}, {"scenes", f.header.scenes}, {"options", f.header.options}};
    if (i == 0) {
      merged.header = f.header;
    } else {
      const io::Json first{{"experiment", merged.header.experiment},
                           {"scenes", merged.header.scenes},
                           {"options", merged.header.options}};
      const auto diffs = io::json_differences(first, here);
      if (!diffs.empty()) {
        throw InputError(dirs[i], {},
                         "holds results of another run than " + dirs[0] + ": " +
                             io::describe_differences(diffs, dirs[0], dirs[i]) + "; shards to merge must share every option");
      }
    }
    for (SceneRecords& s : f.scenes) {
      if (const auto [it, fresh] = owner.emplace(s.scene, dirs[i]); !fresh) {
        if (twice.empty()) {
          twice_example.append(" (scene ").append(std::to_string(s.scene)).append(" is in ").append(it->second);
          twice_example.append(" and ").append(dirs[i]).append(")");
        }
        twice.push_back(s.scene);
        continue;
      }
      merged.scenes.push_back(std::move(s));
    }
  }
  if (!twice.empty()) {
    std::sort(twice.begin(), twice.end());
    throw InputError("merge", {},
                     std::to_string(twice.size()) + " scene(s) are in more than one folder: " + scene_ranges(twice) +
                         twice_example + "; merge each shard's folder once");
  }
  std::sort(merged.scenes.begin(), merged.scenes.end(),
            [](const SceneRecords& a, const SceneRecords& b) { return a.scene < b.scene; });
  for (std::size_t s = 0, k = 0; s < merged.header.scenes; ++s) {
    if (k < merged.scenes.size() && merged.scenes[k].scene == s) {
      ++k;
    } else {
      merged.missing.push_back(s);
    }
  }
  return merged;
}

std::string scene_ranges(std::span<const std::size_t> scenes, std::size_t max_ranges) {
  std::string out;
  std::size_t ranges = 0, i = 0;
  for (; i < scenes.size() && ranges < max_ranges; ++ranges) {
    std::size_t j = i;
    while (j + 1 < scenes.size() && scenes[j + 1] == scenes[j] + 1) ++j;
    if (!out.empty()) out.append(", ");
    out.append(std::to_string(scenes[i]));
    if (j > i) out.append("-").append(std::to_string(scenes[j]));
    i = j + 1;
  }
  if (i < scenes.size()) out.append(" and ").append(std::to_string(scenes.size() - i)).append(" more");
  return out;
}

}  // namespace mog::experiments
