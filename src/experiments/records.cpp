#include "mog/experiments/records.hpp"

#include <algorithm>
#include <initializer_list>
#include <limits>
#include <string_view>
#include <vector>

#include "mog/grasp/ranking.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/options_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::experiments {

namespace {

using io::path_index;
using io::path_key;

std::size_t read_size(const io::Json& obj, std::string_view key, const std::string& path) {
  return static_cast<std::size_t>(io::require_uint(io::require_field(obj, key, path), path_key(path, key)));
}

// the run both experiments share, but its threads (they change no result).
io::Json run_to_json(const ProtocolRun& o, const model::ObjectLibrary& library) {
  return io::Json{{"object_counts", o.object_counts},
                  {"combinations", o.combinations},
                  {"scenes_per_combination", o.scenes_per_combination},
                  {"seed", o.seed},
                  {"candidates", io::candidate_options_to_json(o.candidates)},
                  {"physics", io::physics_options_to_json(o.physics)},
                  {"protocol", protocol_options_to_json(o.protocol)},
                  {"library", io::library_fingerprint(library)}};
}

// the run of run_to_json (its threads the default) from an experiment's options, whose
// fields beside it are `own`; any other field is refused.
ProtocolRun run_from_json(const io::Json& j, const std::string& path, std::initializer_list<std::string_view> own) {
  io::require_object(j, path);
  std::vector<std::string_view> fields{"object_counts", "combinations", "scenes_per_combination", "seed",
                                       "candidates",    "physics",      "protocol",               "library"};
  fields.insert(fields.end(), own);
  io::reject_unknown_keys(j, fields, path);
  ProtocolRun o;
  const std::string counts_path = path_key(path, "object_counts");
  const io::Json& counts = io::require_array(io::require_field(j, "object_counts", path), counts_path);
  o.object_counts.clear();
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const std::uint64_t n = io::require_uint(counts[i], path_index(counts_path, i));
    if (n < 2 || n > 7) throw InputError({}, path_index(counts_path, i), "object counts must be 2 to 7, got " + io::brief(counts[i]));
    o.object_counts.push_back(static_cast<std::size_t>(n));
  }
  o.combinations = read_size(j, "combinations", path);
  o.scenes_per_combination = read_size(j, "scenes_per_combination", path);
  o.seed = io::require_uint(io::require_field(j, "seed", path), path_key(path, "seed"));
  o.candidates = io::candidate_options_from_json(io::require_field(j, "candidates", path), path_key(path, "candidates"));
  o.physics = io::physics_options_from_json(io::require_field(j, "physics", path), path_key(path, "physics"));
  o.protocol = protocol_options_from_json(io::require_field(j, "protocol", path), path_key(path, "protocol"));
  if (const io::Json* lib = io::optional_field(j, "library")) io::require_string(*lib, path_key(path, "library"));
  return o;
}

}  // namespace

io::Json protocol_options_to_json(const ProtocolOptions& o) {
  return io::Json{{"gap_m", o.gap_m}, {"jitter_m", o.jitter_m}, {"yaw_rad", o.yaw_rad}, {"max_attempts", o.max_attempts}};
}

ProtocolOptions protocol_options_from_json(const io::Json& j, const std::string& path) {
  io::require_object(j, path);
  io::reject_unknown_keys(j, {"gap_m", "jitter_m", "yaw_rad", "max_attempts"}, path);
  ProtocolOptions o;
  if (const io::Json* v = io::optional_field(j, "gap_m")) o.gap_m = io::require_number(*v, path_key(path, "gap_m"));
  if (const io::Json* v = io::optional_field(j, "jitter_m")) o.jitter_m = io::require_number(*v, path_key(path, "jitter_m"));
  if (const io::Json* v = io::optional_field(j, "yaw_rad")) o.yaw_rad = io::require_number(*v, path_key(path, "yaw_rad"));
  if (io::optional_field(j, "max_attempts") != nullptr) o.max_attempts = read_size(j, "max_attempts", path);
  return o;
}

io::Json conditions_options_to_json(const ConditionsExperimentOptions& o, const model::ObjectLibrary& library) {
  io::Json j = run_to_json(o.run, library);
  if (o.admissible_only) j["admissible_only"] = true;
  if (o.record_candidates) j["record_candidates"] = true;
  return j;
}

ConditionsExperimentOptions conditions_options_from_json(const io::Json& j, const std::string& path) {
  ConditionsExperimentOptions o;
  o.run = run_from_json(j, path, {"admissible_only", "record_candidates"});
  if (const io::Json* v = io::optional_field(j, "admissible_only")) {
    o.admissible_only = io::require_bool(*v, path_key(path, "admissible_only"));
  }
  if (const io::Json* v = io::optional_field(j, "record_candidates")) {
    o.record_candidates = io::require_bool(*v, path_key(path, "record_candidates"));
  }
  return o;
}

io::Json planning_options_to_json(const PlanningExperimentOptions& o, const model::ObjectLibrary& library) {
  io::Json j = run_to_json(o.run, library);
  io::Json methods = io::Json::array();
  for (const plan::Method m : o.methods) methods.push_back(std::string(plan::to_string(m)));
  j["methods"] = std::move(methods);
  j["ranking"] = std::string(grasp::to_string(o.ranking));
  return j;
}

PlanningExperimentOptions planning_options_from_json(const io::Json& j, const std::string& path) {
  PlanningExperimentOptions o;
  o.run = run_from_json(j, path, {"methods", "ranking"});
  // results folders written before the predicted ranking existed used the paper's.
  if (const io::Json* v = io::optional_field(j, "ranking")) o.ranking = io::ranking_from_json(*v, path_key(path, "ranking"));
  const std::string methods_path = path_key(path, "methods");
  const io::Json& methods = io::require_array(io::require_field(j, "methods", path), methods_path);
  o.methods.clear();
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const std::string name = io::require_string(methods[i], path_index(methods_path, i));
    const std::optional<plan::Method> m = plan::parse_method(name);
    if (!m) throw InputError({}, path_index(methods_path, i), "unknown method " + io::brief(methods[i]));
    o.methods.push_back(*m);
  }
  return o;
}

io::Json scene_conditions_to_json(const SceneConditionCounts& c) {
  io::Json j{{"objects", c.objects}, {"scene", c.scene}};
  for (const ConditionCounter& k : kConditionCounters) j[k.name] = c.counts.*k.member;
  if (!c.candidates.empty()) {
    io::Json list = io::Json::array();
    for (const LabelledCandidate& l : c.candidates) {
      list.push_back(io::Json{{"candidate", l.candidate},
                              {"admissible", l.admissible},
                              {"verdict", std::string(physics::to_string(l.verdict))},
                              {"features", l.features}});
    }
    j["labelled"] = std::move(list);
  }
  return j;
}

SceneConditionCounts scene_conditions_from_json(const io::Json& j, const std::string& path) {
  io::require_object(j, path);
  SceneConditionCounts c;
  c.objects = read_size(j, "objects", path);
  c.scene = read_size(j, "scene", path);
  c.counts.objects = c.objects;
  c.counts.scenes = 1;
  for (const ConditionCounter& k : kConditionCounters) c.counts.*k.member = read_size(j, k.name, path);
  if (const io::Json* list = io::optional_field(j, "labelled")) {
    const std::string list_path = path_key(path, "labelled");
    io::require_array(*list, list_path);
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string at = path_index(list_path, i);
      const io::Json& item = (*list)[i];
      io::require_object(item, at);
      io::reject_unknown_keys(item, {"candidate", "admissible", "verdict", "features"}, at);
      LabelledCandidate l{.objects = c.objects, .scene = c.scene};
      const std::uint64_t index = io::require_uint(io::require_field(item, "candidate", at), path_key(at, "candidate"));
      if (index > std::numeric_limits<std::uint32_t>::max()) {
        throw InputError({}, path_key(at, "candidate"), "is out of range: " + io::brief(item["candidate"]));
      }
      l.candidate = static_cast<std::uint32_t>(index);
      l.admissible = io::require_bool(io::require_field(item, "admissible", at), path_key(at, "admissible"));
      const std::string verdict = io::require_string(io::require_field(item, "verdict", at), path_key(at, "verdict"));
      bool known = false;
      for (const auto v : {physics::Verdict::success, physics::Verdict::failure, physics::Verdict::inconclusive}) {
        if (physics::to_string(v) == verdict) {
          l.verdict = v;
          known = true;
        }
      }
      if (!known) throw InputError({}, path_key(at, "verdict"), "unknown verdict " + io::brief(item["verdict"]));
      const std::string features_path = path_key(at, "features");
      const io::Json& features = io::require_array(io::require_field(item, "features", at), features_path);
      if (features.size() != l.features.size()) {
        throw InputError({}, features_path, "expected " + std::to_string(l.features.size()) + " numbers, got " +
                                                std::to_string(features.size()));
      }
      for (std::size_t k = 0; k < features.size(); ++k) {
        l.features[k] = io::require_number(features[k], path_index(features_path, k));
      }
      c.candidates.push_back(l);
    }
  }
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    const bool known = key == "objects" || key == "scene" || key == "labelled" ||
                       std::any_of(kConditionCounters.begin(), kConditionCounters.end(),
                                   [&key](const ConditionCounter& k) { return key == k.name; });
    if (!known) throw InputError({}, path_key(path, key), "unknown field");
  }
  return c;
}

io::Json plan_record_to_json(const PlanRecord& r) {
  return io::Json{{"objects", r.objects},
                  {"scene", r.scene},
                  {"method", std::string(plan::to_string(r.method))},
                  {"found", r.found},
                  {"collision_free", r.collision_free},
                  {"filtered", r.filtered},
                  {"simulated", r.simulated},
                  {"inconclusive", r.inconclusive},
                  {"planning_time_s", r.planning_time_s},
                  {"simulation_times_s", r.simulation_times_s}};
}

PlanRecord plan_record_from_json(const io::Json& j, const std::string& path) {
  io::require_object(j, path);
  io::reject_unknown_keys(j, {"objects", "scene", "method", "found", "collision_free", "filtered", "simulated",
                              "inconclusive", "planning_time_s", "simulation_times_s"},
                          path);
  PlanRecord r;
  r.objects = read_size(j, "objects", path);
  r.scene = read_size(j, "scene", path);
  const io::Json& method = io::require_field(j, "method", path);
  const std::optional<plan::Method> m = plan::parse_method(io::require_string(method, path_key(path, "method")));
  if (!m) throw InputError({}, path_key(path, "method"), "unknown method " + io::brief(method));
  r.method = *m;
  r.found = io::require_bool(io::require_field(j, "found", path), path_key(path, "found"));
  r.collision_free = read_size(j, "collision_free", path);
  r.filtered = read_size(j, "filtered", path);
  r.simulated = read_size(j, "simulated", path);
  r.inconclusive = read_size(j, "inconclusive", path);
  r.planning_time_s = io::require_number(io::require_field(j, "planning_time_s", path), path_key(path, "planning_time_s"));
  const std::string times_path = path_key(path, "simulation_times_s");
  const io::Json& times = io::require_array(io::require_field(j, "simulation_times_s", path), times_path);
  for (std::size_t i = 0; i < times.size(); ++i) r.simulation_times_s.push_back(io::require_number(times[i], path_index(times_path, i)));
  return r;
}

}  // namespace mog::experiments
