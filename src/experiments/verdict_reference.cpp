#include "mog/experiments/verdict_reference.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <thread>
#include <tuple>

#include "mog/io/scene_json.hpp"
#include "mog/model/enum_names.hpp"
#include "mog/model/input_error.hpp"
#include "mog/physics/mujoco_simulator.hpp"

namespace mog::experiments {

namespace {

constexpr std::array<model::EnumName<CheckPick>, 5> kPickNames{{{CheckPick::admissible, "admissible"},
                                                                 {CheckPick::area, "area"},
                                                                 {CheckPick::diameter, "diameter"},
                                                                 {CheckPick::subgroup, "subgroup"},
                                                                 {CheckPick::colliding, "colliding"}}};
constexpr std::array<model::EnumName<OutcomeClass>, 8> kClassNames{{{OutcomeClass::success, "success"},
                                                                    {OutcomeClass::escaped, "escaped"},
                                                                    {OutcomeClass::not_in_line, "not_in_line"},
                                                                    {OutcomeClass::not_lifted, "not_lifted"},
                                                                    {OutcomeClass::jaws_land, "jaws_land"},
                                                                    {OutcomeClass::out_of_reach, "out_of_reach"},
                                                                    {OutcomeClass::inconclusive, "inconclusive"},
                                                                    {OutcomeClass::other, "other"}}};
constexpr std::array kVerdicts{physics::Verdict::success, physics::Verdict::failure, physics::Verdict::inconclusive};

std::size_t verdict_index(physics::Verdict v) {
  return static_cast<std::size_t>(std::find(kVerdicts.begin(), kVerdicts.end(), v) - kVerdicts.begin());
}

std::optional<physics::Verdict> parse_verdict(std::string_view text) {
  for (const physics::Verdict v : kVerdicts) {
    if (physics::to_string(v) == text) return v;
  }
  return std::nullopt;
}

// m indices spread evenly over [0, size): the middle of each of m equal slices.
std::vector<std::size_t> spread(std::size_t size, std::size_t m) {
  std::vector<std::size_t> out;
  if (size == 0 || m == 0) return out;
  if (size <= m) {
    for (std::size_t i = 0; i < size; ++i) out.push_back(i);
    return out;
  }
  for (std::size_t j = 0; j < m; ++j) out.push_back((2 * j + 1) * size / (2 * m));
  return out;
}

std::vector<std::size_t> all_of(const model::Scene& s) {
  std::vector<std::size_t> all(s.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

// the first two objects of the row; the first of a two-object row.
std::vector<std::size_t> subgroup_of(const model::Scene& s) {
  return s.size() <= 2 ? std::vector<std::size_t>{0} : std::vector<std::size_t>{0, 1};
}

// the checks of one scene, in pick order.
void draw_checks(const ReferenceScene& rs, const VerdictReferenceOptions& o, std::vector<ReferenceCheck>& out) {
  const auto add = [&](const std::vector<std::size_t>& group, CheckPick pick, std::size_t rank, const grasp::Grasp& g) {
    ReferenceCheck c;
    c.objects = rs.objects;
    c.scene = rs.index;
    c.group = group;
    c.pick = pick;
    c.rank = rank;
    c.grasp = g;
    out.push_back(std::move(c));
  };
  const std::vector<std::size_t> group = all_of(rs.scene);
  const grasp::GraspEvaluator ev(rs.scene, group);
  const grasp::CandidateSet set = grasp::generate_candidates(ev, o.run.candidates);
  std::vector<std::size_t> admissible, area, diameter;
  for (std::size_t i = 0; i < set.ranked.size(); ++i) {
    const grasp::ConditionResult& c = set.ranked[i].conditions;
    if (c.reason == grasp::Reason::admissible) {
      admissible.push_back(i);
    } else if (!c.area_ok) {
      area.push_back(i);
    } else if (!c.diameter_ok) {
      diameter.push_back(i);
    }
  }
  const std::size_t best = std::min(admissible.size(), o.admissible_per_scene);
  for (std::size_t k = 0; k < best; ++k) add(group, CheckPick::admissible, admissible[k], set.ranked[admissible[k]].grasp);
  for (const std::size_t k : spread(admissible.size() - best, o.admissible_spread_per_scene)) {
    add(group, CheckPick::admissible, admissible[best + k], set.ranked[admissible[best + k]].grasp);
  }
  for (const std::size_t k : spread(area.size(), o.area_per_scene)) {
    add(group, CheckPick::area, area[k], set.ranked[area[k]].grasp);
  }
  for (const std::size_t k : spread(diameter.size(), o.diameter_per_scene)) {
    add(group, CheckPick::diameter, diameter[k], set.ranked[diameter[k]].grasp);
  }
  for (const std::size_t k : spread(set.colliding.size(), o.colliding_per_scene)) {
    add(group, CheckPick::colliding, k, set.colliding[k].grasp);
  }
  const std::vector<std::size_t> sub = subgroup_of(rs.scene);
  const grasp::GraspEvaluator sub_ev(rs.scene, sub);
  const grasp::CandidateSet sub_set = grasp::generate_candidates(sub_ev, o.run.candidates);
  std::size_t taken = 0;
  for (std::size_t i = 0; i < sub_set.ranked.size() && taken < o.subgroup_per_scene; ++i) {
    if (sub_set.ranked[i].conditions.reason != grasp::Reason::admissible) continue;
    add(sub, CheckPick::subgroup, i, sub_set.ranked[i].grasp);
    ++taken;
  }
}

double round_gap_mm(double gap_m) { return std::round(gap_m * 1e7) / 1e4; }

std::string line_path(std::size_t line) { return "line " + std::to_string(line); }

// a non-negative integer field.
std::size_t require_index(const io::Json& v, const std::string& path, std::size_t below) {
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0)) {
    throw InputError({}, path, "must be a non-negative integer, got " + io::brief(v));
  }
  const auto n = v.get<std::uint64_t>();
  if (n >= below) throw InputError({}, path, "must be below " + std::to_string(below) + ", got " + io::brief(v));
  return static_cast<std::size_t>(n);
}

std::vector<std::size_t> require_indices(const io::Json& v, const std::string& path, std::size_t below) {
  const io::Json& a = io::require_array(v, path);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t k = require_index(a[i], io::path_index(path, i), below);
    if (std::find(out.begin(), out.end(), k) != out.end()) {
      throw InputError({}, io::path_index(path, i), "repeats object " + std::to_string(k));
    }
    out.push_back(k);
  }
  return out;
}

// [objects, index] of a scene or check line.
std::pair<std::size_t, std::size_t> require_scene_key(const io::Json& v, const std::string& path) {
  const io::Json& a = io::require_array(v, path);
  if (a.size() != 2) throw InputError({}, path, "must be [objects, scene index], got " + io::brief(v));
  const std::size_t n = require_index(a[0], io::path_index(path, 0), 8);
  if (n < 2) throw InputError({}, io::path_index(path, 0), "object counts are 2 to 7, got " + io::brief(a[0]));
  return {n, require_index(a[1], io::path_index(path, 1), 1000000)};
}

ReferenceCheck parse_check(const io::Json& j, const std::string& path, const VerdictReference& ref) {
  io::reject_unknown_keys(j, {"check", "group", "pick", "rank", "grasp", "verdict", "class", "gap_mm", "held", "reason"},
                          path);
  ReferenceCheck c;
  std::tie(c.objects, c.scene) = require_scene_key(io::require_field(j, "check", path), io::path_key(path, "check"));
  const ReferenceScene* rs = ref.find_scene(c.objects, c.scene);
  if (rs == nullptr) {
    throw InputError({}, io::path_key(path, "check"),
                     "names a scene that no earlier line gives: " + io::brief(j.at("check")));
  }
  const std::size_t size = rs->scene.size();
  c.group = require_indices(io::require_field(j, "group", path), io::path_key(path, "group"), size);
  if (c.group.empty()) throw InputError({}, io::path_key(path, "group"), "must not be empty");
  const std::string pick = io::require_string(io::require_field(j, "pick", path), io::path_key(path, "pick"));
  const auto p = parse_check_pick(pick);
  if (!p) throw InputError({}, io::path_key(path, "pick"), "unknown pick \"" + pick + "\"");
  c.pick = *p;
  c.rank = require_index(io::require_field(j, "rank", path), io::path_key(path, "rank"), 100000000);
  const std::string gpath = io::path_key(path, "grasp");
  const io::Json& g = io::require_array(io::require_field(j, "grasp", path), gpath);
  if (g.size() != 3) throw InputError({}, gpath, "must be [x, y, theta], got " + io::brief(g));
  c.grasp = {io::require_number(g[0], io::path_index(gpath, 0)), io::require_number(g[1], io::path_index(gpath, 1)),
             io::require_number(g[2], io::path_index(gpath, 2))};
  const std::string verdict = io::require_string(io::require_field(j, "verdict", path), io::path_key(path, "verdict"));
  const auto v = parse_verdict(verdict);
  if (!v) throw InputError({}, io::path_key(path, "verdict"), "unknown verdict \"" + verdict + "\"");
  c.recorded.verdict = *v;
  const std::string cls = io::require_string(io::require_field(j, "class", path), io::path_key(path, "class"));
  const auto oc = parse_outcome_class(cls);
  if (!oc) throw InputError({}, io::path_key(path, "class"), "unknown class \"" + cls + "\"");
  c.recorded.outcome = *oc;
  c.recorded.final_gap_m = 1e-3 * io::require_number(io::require_field(j, "gap_mm", path), io::path_key(path, "gap_mm"));
  c.recorded.held = require_indices(io::require_field(j, "held", path), io::path_key(path, "held"), size);
  std::sort(c.recorded.held.begin(), c.recorded.held.end());
  if (const io::Json* r = io::optional_field(j, "reason")) c.recorded.reason = io::require_string(*r, io::path_key(path, "reason"));
  return c;
}

std::size_t require_count(const io::Json& header, std::string_view key, const std::string& path) {
  return require_index(io::require_field(header, key, path), io::path_key(path, key), 1000000000);
}

}  // namespace

std::string_view to_string(CheckPick p) { return model::name_of(kPickNames, p); }

std::optional<CheckPick> parse_check_pick(std::string_view text) { return model::value_of(kPickNames, text); }

std::string_view to_string(OutcomeClass c) { return model::name_of(kClassNames, c); }

std::optional<OutcomeClass> parse_outcome_class(std::string_view text) { return model::value_of(kClassNames, text); }

OutcomeClass classify_outcome(const physics::SimulationResult& r) {
  using physics::FailureKind;
  if (r.verdict == physics::Verdict::success) return OutcomeClass::success;
  if (r.verdict == physics::Verdict::inconclusive) return OutcomeClass::inconclusive;
  switch (r.failure.kind) {
    case FailureKind::jaws_land: return OutcomeClass::jaws_land;
    case FailureKind::escaped: return OutcomeClass::escaped;
    case FailureKind::not_in_line:
    case FailureKind::gap_too_small: return OutcomeClass::not_in_line;
    case FailureKind::not_lifted: return OutcomeClass::not_lifted;
    case FailureKind::out_of_reach: return OutcomeClass::out_of_reach;
    default: return OutcomeClass::other;
  }
}

CheckOutcome check_outcome(const physics::SimulationResult& r) {
  CheckOutcome o;
  o.verdict = r.verdict;
  o.outcome = classify_outcome(r);
  o.reason = r.reason;
  o.final_gap_m = r.final_gap_m;
  o.held = r.held;
  std::sort(o.held.begin(), o.held.end());
  return o;
}

std::unique_ptr<physics::GraspSimulator> make_check_simulator(const VerdictReference& ref, const ReferenceCheck& check,
                                                              const physics::PhysicsOptions& physics) {
  const ReferenceScene* rs = ref.find_scene(check.objects, check.scene);
  if (rs == nullptr) throw std::invalid_argument("make_check_simulator: the check names a scene the set does not have");
  std::vector<geom::Vec2> focus;
  for (const std::size_t i : check.group) {
    const auto v = rs->scene.object(i).footprint().vertices();
    focus.insert(focus.end(), v.begin(), v.end());
  }
  return physics::make_mujoco_simulator(rs->scene, physics, focus);
}

const ReferenceScene* VerdictReference::find_scene(std::size_t objects, std::size_t index) const {
  for (const ReferenceScene& s : scenes) {
    if (s.objects == objects && s.index == index) return &s;
  }
  return nullptr;
}

double VerdictComparison::agreement() const {
  return checks == 0 ? 1.0 : static_cast<double>(verdict_agree) / static_cast<double>(checks);
}

VerdictReference record_verdict_reference(const VerdictReferenceOptions& o, const model::ObjectLibrary& library,
                                          const VerdictProgress& progress) {
  VerdictReference ref;
  ref.seed = o.run.seed;
  ref.combinations = o.run.combinations;
  ref.scenes_per_combination = o.run.scenes_per_combination;
  ref.criterion = o.run.physics.criterion;
  ref.positions = o.run.candidates.num_positions;
  ref.orientations = o.run.candidates.num_orientations;
  for (const std::size_t n : o.run.object_counts) {
    const std::vector<model::Scene> scenes = protocol_scenes(o.run, n, library);
    for (std::size_t k = 0; k < scenes.size(); ++k) ref.scenes.push_back({n, k, scenes[k]});
  }
  for (const ReferenceScene& rs : ref.scenes) draw_checks(rs, o, ref.checks);
  std::vector<std::size_t> all(ref.checks.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const std::vector<CheckOutcome> outcomes = replay_verdicts(ref, all, o.run.physics, o.run.threads, progress);
  for (std::size_t i = 0; i < all.size(); ++i) ref.checks[i].recorded = outcomes[i];
  return ref;
}

std::vector<std::size_t> verdict_subset(const VerdictReference& ref, std::size_t scene_stride) {
  const std::size_t stride = std::max<std::size_t>(1, scene_stride);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < ref.checks.size(); ++i) {
    if (ref.checks[i].scene % stride == 0) out.push_back(i);
  }
  return out;
}

std::vector<CheckOutcome> replay_verdicts(const VerdictReference& ref, std::span<const std::size_t> indices,
                                          const physics::PhysicsOptions& physics_options, std::size_t threads,
                                          const VerdictProgress& progress) {
  physics::PhysicsOptions po = physics_options;
  po.criterion = ref.criterion;
  // one simulator per scene and group, in order of first appearance.
  using Key = std::tuple<std::size_t, std::size_t, std::vector<std::size_t>>;
  std::map<Key, std::size_t> slot_of;
  std::vector<std::vector<std::size_t>> slots;  // positions in `indices`
  for (std::size_t p = 0; p < indices.size(); ++p) {
    const ReferenceCheck& c = ref.checks.at(indices[p]);
    const Key key{c.objects, c.scene, c.group};
    const auto [it, inserted] = slot_of.emplace(key, slots.size());
    if (inserted) slots.emplace_back();
    slots[it->second].push_back(p);
  }
  std::vector<CheckOutcome> out(indices.size());
  const std::size_t workers = std::max<std::size_t>(1, threads);
  std::size_t done = 0;
  for (const std::vector<std::size_t>& slot : slots) {
    const auto sim = make_check_simulator(ref, ref.checks[indices[slot.front()]], po);
    const auto work = [&](std::size_t from) {
      for (std::size_t k = from; k < slot.size(); k += workers) {
        const ReferenceCheck& c = ref.checks[indices[slot[k]]];
        out[slot[k]] = check_outcome(sim->simulate(c.grasp, c.group));
      }
    };
    {
      std::vector<std::jthread> pool;
      for (std::size_t t = 1; t < workers && t < slot.size(); ++t) pool.emplace_back(work, t);
      work(0);
    }
    done += slot.size();
    if (progress) progress(done, indices.size());
  }
  return out;
}

VerdictComparison compare_verdicts(const VerdictReference& ref, std::span<const std::size_t> indices,
                                   std::span<const CheckOutcome> now) {
  if (indices.size() != now.size()) throw std::invalid_argument("compare_verdicts: one outcome per check");
  VerdictComparison c;
  std::map<std::size_t, VerdictComparison::Group> by_objects;
  std::map<CheckPick, VerdictComparison::Group> by_pick;
  for (std::size_t p = 0; p < indices.size(); ++p) {
    const ReferenceCheck& check = ref.checks.at(indices[p]);
    const CheckOutcome& was = check.recorded;
    const CheckOutcome& is = now[p];
    const bool verdict_same = was.verdict == is.verdict;
    const bool class_same = was.outcome == is.outcome;
    const bool held_same = was.held == is.held;
    ++c.checks;
    c.verdict_agree += verdict_same ? 1 : 0;
    c.class_agree += class_same ? 1 : 0;
    c.held_agree += held_same ? 1 : 0;
    ++c.confusion[verdict_index(was.verdict)][verdict_index(is.verdict)];
    // a check that was not simulated has gap 0 both times; compare at the file's rounding.
    const double gap_diff = 1e-3 * std::abs(round_gap_mm(is.final_gap_m) - round_gap_mm(was.final_gap_m));
    c.max_gap_difference_m = std::max(c.max_gap_difference_m, gap_diff);
    c.gap_differs_over_0_1mm += gap_diff > 1e-4 ? 1 : 0;
    VerdictComparison::Group& go = by_objects[check.objects];
    go.key = std::to_string(check.objects);
    ++go.checks;
    go.agree += verdict_same ? 1 : 0;
    VerdictComparison::Group& gp = by_pick[check.pick];
    gp.key = std::string(to_string(check.pick));
    ++gp.checks;
    gp.agree += verdict_same ? 1 : 0;
    if (!verdict_same || !class_same || !held_same) {
      c.differences.push_back({indices[p], is, !verdict_same, !class_same, !held_same});
    }
  }
  for (auto& [n, g] : by_objects) c.by_objects.push_back(g);
  for (auto& [pick, g] : by_pick) c.by_pick.push_back(g);
  return c;
}

std::string verdict_reference_to_jsonl(const VerdictReference& ref) {
  std::string out;
  io::Json header = io::Json::object();
  header["mog_verdicts"] = 1;
  header["seed"] = ref.seed;
  header["combinations"] = ref.combinations;
  header["scenes_per_combination"] = ref.scenes_per_combination;
  header["criterion"] = std::string(physics::to_string(ref.criterion));
  header["positions"] = ref.positions;
  header["orientations"] = ref.orientations;
  header["scenes"] = ref.scenes.size();
  header["checks"] = ref.checks.size();
  out += header.dump() + "\n";
  for (const ReferenceScene& s : ref.scenes) {
    io::Json j = io::Json::object();
    j["scene"] = io::Json::array({s.objects, s.index});
    j["document"] = io::scene_to_json(s.scene);
    // the protocol's gripper is the default one: a scene file without it means the same.
    if (io::gripper_to_json(s.scene.gripper()) == io::gripper_to_json(model::Gripper{})) j["document"].erase("gripper");
    out += j.dump() + "\n";
  }
  for (const ReferenceCheck& c : ref.checks) {
    io::Json j = io::Json::object();
    j["check"] = io::Json::array({c.objects, c.scene});
    j["group"] = c.group;
    j["pick"] = std::string(to_string(c.pick));
    j["rank"] = c.rank;
    j["grasp"] = io::Json::array({c.grasp.x, c.grasp.y, c.grasp.theta});
    j["verdict"] = std::string(physics::to_string(c.recorded.verdict));
    j["class"] = std::string(to_string(c.recorded.outcome));
    j["gap_mm"] = round_gap_mm(c.recorded.final_gap_m);
    j["held"] = c.recorded.held;
    if (c.recorded.outcome == OutcomeClass::inconclusive || c.recorded.outcome == OutcomeClass::other) {
      j["reason"] = c.recorded.reason;
    }
    out += j.dump() + "\n";
  }
  return out;
}

VerdictReference parse_verdict_reference(std::string_view text, const std::string& source,
                                         const model::ObjectLibrary& library) {
  VerdictReference ref;
  std::size_t line_no = 0;
  std::size_t scenes_expected = 0, checks_expected = 0;
  bool have_header = false;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const std::string path = line_path(line_no);
    try {
      io::Json j;
      try {
        j = io::parse_json(line, source);
      } catch (const io::JsonSyntaxError& e) {  // one line: its column alone
        throw InputError(source, path,
                         std::string(e.kind()) + " at column " + std::to_string(e.column()) + ": " + e.description());
      } catch (const InputError& e) {
        throw InputError(source, path, e.message());
      }
      io::require_object(j, path);
      if (!have_header) {
        io::reject_unknown_keys(j, {"mog_verdicts", "seed", "combinations", "scenes_per_combination", "criterion",
                                    "positions", "orientations", "scenes", "checks"},
                                path);
        const io::Json& version = io::require_field(j, "mog_verdicts", path);
        if (version != 1) {
          throw InputError({}, io::path_key(path, "mog_verdicts"), "must be 1 (this format), got " + io::brief(version));
        }
        const io::Json& seed = io::require_field(j, "seed", path);
        if (!seed.is_number_unsigned()) {
          throw InputError({}, io::path_key(path, "seed"), "must be a non-negative integer, got " + io::brief(seed));
        }
        ref.seed = seed.get<std::uint64_t>();
        ref.combinations = require_count(j, "combinations", path);
        ref.scenes_per_combination = require_count(j, "scenes_per_combination", path);
        const std::string crit = io::require_string(io::require_field(j, "criterion", path), io::path_key(path, "criterion"));
        const auto c = physics::parse_criterion(crit);
        if (!c) throw InputError({}, io::path_key(path, "criterion"), "unknown criterion \"" + crit + "\"");
        ref.criterion = *c;
        ref.positions = require_count(j, "positions", path);
        ref.orientations = require_count(j, "orientations", path);
        scenes_expected = require_count(j, "scenes", path);
        checks_expected = require_count(j, "checks", path);
        have_header = true;
      } else if (j.contains("scene")) {
        io::reject_unknown_keys(j, {"scene", "document"}, path);
        if (!ref.checks.empty()) throw InputError({}, path, "a scene line after the first check line");
        const auto [n, k] = require_scene_key(j.at("scene"), io::path_key(path, "scene"));
        if (ref.find_scene(n, k) != nullptr) {
          throw InputError({}, io::path_key(path, "scene"), "repeats scene " + io::brief(j.at("scene")));
        }
        const io::Json& doc = io::require_object(io::require_field(j, "document", path), io::path_key(path, "document"));
        model::Scene scene = [&] {
          try {
            return io::parse_scene(doc.dump(), source, library);
          } catch (const InputError& e) {
            const std::string at = io::path_key(path, "document");
            throw InputError({}, e.path().empty() ? at : io::path_key(at, e.path()), e.message());
          }
        }();
        if (scene.size() != n) {
          throw InputError({}, io::path_key(path, "document"),
                           "has " + std::to_string(scene.size()) + " objects, the line says " + std::to_string(n));
        }
        ref.scenes.push_back({n, k, std::move(scene)});
      } else {
        ref.checks.push_back(parse_check(j, path, ref));
      }
    } catch (const InputError& e) {
      if (!e.source().empty()) throw;
      throw e.with_source(source);
    }
  }
  if (!have_header) throw InputError(source, {}, "is empty; expected a header line {\"mog_verdicts\": 1, ...}");
  if (ref.scenes.size() != scenes_expected || ref.checks.size() != checks_expected) {
    throw InputError(source, line_path(1),
                     "promises " + std::to_string(scenes_expected) + " scenes and " + std::to_string(checks_expected) +
                         " checks, the file has " + std::to_string(ref.scenes.size()) + " and " +
                         std::to_string(ref.checks.size()) + " (truncated?)");
  }
  return ref;
}

io::Json verdict_reference_summary_to_json(const VerdictReference& ref) {
  io::Json j = io::Json::object();
  j["scenes"] = ref.scenes.size();
  j["checks"] = ref.checks.size();
  j["seed"] = ref.seed;
  j["criterion"] = std::string(physics::to_string(ref.criterion));
  // checks per pick and class.
  io::Json table = io::Json::object();
  for (const model::EnumName<CheckPick>& pick : kPickNames) {
    const CheckPick p = pick.value;
    io::Json row = io::Json::object();
    std::size_t total = 0;
    for (const model::EnumName<OutcomeClass>& cls : kClassNames) {
      const OutcomeClass cl = cls.value;
      const auto count = static_cast<std::size_t>(std::count_if(ref.checks.begin(), ref.checks.end(), [&](const ReferenceCheck& c) {
        return c.pick == p && c.recorded.outcome == cl;
      }));
      if (count > 0) row[std::string(cls.name)] = count;
      total += count;
    }
    row["total"] = total;
    table[std::string(pick.name)] = std::move(row);
  }
  j["by_pick_and_class"] = std::move(table);
  io::Json classes = io::Json::object();
  for (const model::EnumName<OutcomeClass>& cls : kClassNames) {
    const OutcomeClass cl = cls.value;
    classes[std::string(cls.name)] = static_cast<std::size_t>(std::count_if(
        ref.checks.begin(), ref.checks.end(), [&](const ReferenceCheck& c) { return c.recorded.outcome == cl; }));
  }
  j["by_class"] = std::move(classes);
  io::Json per = io::Json::array();
  std::map<std::size_t, std::array<std::size_t, 4>> counts;  // scenes, checks, successes, failures
  for (const ReferenceScene& s : ref.scenes) ++counts[s.objects][0];
  for (const ReferenceCheck& c : ref.checks) {
    auto& k = counts[c.objects];
    ++k[1];
    k[2] += c.recorded.verdict == physics::Verdict::success ? 1 : 0;
    k[3] += c.recorded.verdict == physics::Verdict::failure ? 1 : 0;
  }
  for (const auto& [n, k] : counts) {
    per.push_back({{"objects", n}, {"scenes", k[0]}, {"checks", k[1]}, {"success", k[2]}, {"failure", k[3]},
                   {"inconclusive", k[1] - k[2] - k[3]}});
  }
  j["by_objects"] = std::move(per);
  return j;
}

io::Json verdict_comparison_to_json(const VerdictReference& ref, const VerdictComparison& c) {
  const auto share = [](std::size_t part, std::size_t whole) {
    return whole == 0 ? 1.0 : static_cast<double>(part) / static_cast<double>(whole);
  };
  const auto groups = [&](const std::vector<VerdictComparison::Group>& gs, const char* key) {
    io::Json a = io::Json::array();
    for (const VerdictComparison::Group& g : gs) {
      a.push_back({{key, g.key}, {"checks", g.checks}, {"agree", g.agree}, {"agreement", share(g.agree, g.checks)}});
    }
    return a;
  };
  const auto outcome = [](const CheckOutcome& o) {
    return io::Json{{"verdict", std::string(physics::to_string(o.verdict))},
                    {"class", std::string(to_string(o.outcome))},
                    {"gap_mm", round_gap_mm(o.final_gap_m)},
                    {"held", o.held},
                    {"reason", o.reason}};
  };
  io::Json j = io::Json::object();
  j["checks"] = c.checks;
  j["verdict_agree"] = c.verdict_agree;
  j["agreement"] = c.agreement();
  j["by_objects"] = groups(c.by_objects, "objects");
  j["by_pick"] = groups(c.by_pick, "pick");
  io::Json confusion = io::Json::object();
  for (std::size_t a = 0; a < 3; ++a) {
    io::Json row = io::Json::object();
    for (std::size_t b = 0; b < 3; ++b) row[std::string(physics::to_string(kVerdicts[b]))] = c.confusion[a][b];
    confusion[std::string(physics::to_string(kVerdicts[a]))] = std::move(row);
  }
  j["confusion_recorded_vs_now"] = std::move(confusion);
  j["class_agreement"] = share(c.class_agree, c.checks);
  j["held_agreement"] = share(c.held_agree, c.checks);
  j["max_gap_difference_mm"] = 1e3 * c.max_gap_difference_m;
  j["gap_differs_over_0_1mm"] = c.gap_differs_over_0_1mm;
  io::Json diffs = io::Json::array();
  for (const VerdictDifference& d : c.differences) {
    const ReferenceCheck& check = ref.checks.at(d.check);
    io::Json what = io::Json::array();
    if (d.verdict_differs) what.push_back("verdict");
    if (d.class_differs) what.push_back("class");
    if (d.held_differs) what.push_back("held");
    diffs.push_back({{"check", d.check},
                     {"objects", check.objects},
                     {"scene", check.scene},
                     {"group", check.group},
                     {"pick", std::string(to_string(check.pick))},
                     {"rank", check.rank},
                     {"grasp", io::Json::array({check.grasp.x, check.grasp.y, check.grasp.theta})},
                     {"differs", std::move(what)},
                     {"recorded", outcome(check.recorded)},
                     {"now", outcome(d.now)}});
  }
  j["differences"] = std::move(diffs);
  return j;
}

}  // namespace mog::experiments
