#include "mog/experiments/picking_experiment.hpp"

#include "mog/experiments/picking_records.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <string_view>
#include <thread>

namespace mog::experiments {

namespace {

PickingRunRecord run_one(const PickingExperimentOptions& o, const model::ObjectLibrary& library, std::size_t table,
                         pick::PickMode mode) {
  const auto start = std::chrono::steady_clock::now();
  const model::Scene scene = paper_table(library, o.seed + table, o.table);
  pick::PickingOptions po = o.picking;
  po.mode = mode;
  po.seed = o.seed + table;
  po.record = false;
  const std::unique_ptr<physics::PickingCell> cell = physics::make_mujoco_cell(scene, o.cell);
  const pick::PickingResult r = pick::run_picking(*cell, po);
  PickingRunRecord rec;
  rec.table = table;
  rec.mode = mode;
  rec.metrics = pick::compute_metrics(r);
  rec.stop = r.stop;
  rec.objects_left = r.objects_left.size();
  rec.fell_off = r.fell_off.size();
  for (const pick::AttemptRecord& a : r.attempts) {
    const bool failed = a.push ? a.execution.failure.kind != physics::FailureKind::none
                               : a.execution.outcome != physics::AttemptOutcome::picked;
    if (failed) ++rec.failures[std::string(physics::to_string(a.execution.failure.kind))];
    rec.attempts.push_back({a.landing_risk, a.execution.outcome == physics::AttemptOutcome::jaws_landed,
                            a.landing_limit_lifted, a.planning_time_s, a.group.size(), a.push.has_value()});
  }
  rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rec;
}

PickingModeSummary summarize_mode(pick::PickMode mode, const std::vector<PickingRunRecord>& records,
                                  const std::vector<double>& planning_times) {
  PickingModeSummary s;
  s.mode = mode;
  std::vector<double> success, picked, pph, attempts, attempt_times, pushes, push_times;
  for (std::size_t b = 0; b + 1 < kLandingBinEdges.size(); ++b) {
    s.landing_calibration.push_back({kLandingBinEdges[b], kLandingBinEdges[b + 1], 0, 0.0, 0});
  }
  s.landing_total = {0.0, 1.0, 0, 0.0, 0};
  for (const PickingRunRecord& r : records) {
    if (r.mode != mode) continue;
    ++s.tables;
    success.push_back(r.metrics.success_rate_percent);
    picked.push_back(r.metrics.picked_percent);
    pph.push_back(r.metrics.pph);
    attempts.push_back(static_cast<double>(r.metrics.attempts));
    pushes.push_back(static_cast<double>(r.metrics.pushes));
    push_times.push_back(r.metrics.push_time_s);
    s.attempts_total += r.metrics.attempts;
    s.successful_attempts += r.metrics.successful_attempts;
    s.objects_picked += r.metrics.objects_picked;
    if (r.stop == pick::StopReason::table_clear) ++s.tables_cleared;
    for (const auto& [kind, n] : r.failures) s.failures[kind] += n;
    for (const PickingAttemptSummary& a : r.attempts) {
      attempt_times.push_back(a.planning_time_s);
      if (!a.push) {
        if (s.group_sizes.size() <= a.group_size) s.group_sizes.resize(a.group_size + 1, 0);
        ++s.group_sizes[a.group_size];
      }
      s.landings += a.landed ? 1 : 0;
      s.landing_limit_lifted += a.landing_limit_lifted ? 1 : 0;
      if (!a.landing_risk) continue;
      const double p = *a.landing_risk;
      // the bin holding p; the last bin also holds 1.
      std::size_t b = 0;
      while (b + 1 < s.landing_calibration.size() && p >= s.landing_calibration[b].hi) ++b;
      for (LandingBin* bin : {&s.landing_calibration[b], &s.landing_total}) {
        ++bin->attempts;
        bin->predicted_sum += p;
        bin->landed += a.landed ? 1 : 0;
      }
    }
  }
  s.attempt_planning_time_s = summarize(attempt_times);
  s.success_rate_percent = summarize(success);
  s.picked_percent = summarize(picked);
  s.pph = summarize(pph);
  s.attempts = summarize(attempts);
  s.pushes = summarize(pushes);
  s.push_time_s = summarize(push_times);
  s.planning_time_s = summarize(planning_times);
  s.objects_per_successful_attempt =
      s.successful_attempts > 0 ? static_cast<double>(s.objects_picked) / static_cast<double>(s.successful_attempts) : 0.0;
  return s;
}

}  // namespace

SceneExperiment picking_scene_experiment(const PickingExperimentOptions& o, const model::ObjectLibrary& library) {
  SceneExperiment e;
  e.name = "picking";
  e.options = picking_experiment_options_to_json(o, library);
  e.scenes = o.tables;
  e.run_scene = [o, library](std::size_t table) {  // a copy: the experiment may outlive the caller's library
    // the modes of one table, at once when threads allow.
    std::vector<PickingRunRecord> runs(o.modes.size());
    std::vector<std::exception_ptr> errors(o.modes.size());
    const auto run = [&](std::size_t k) {
      try {
        runs[k] = run_one(o, library, table, o.modes[k]);
      } catch (...) {
        errors[k] = std::current_exception();
      }
    };
    {
      std::vector<std::jthread> workers;
      for (std::size_t k = 1; k < o.modes.size(); ++k) {
        if (o.threads > k) workers.emplace_back(run, k);
      }
      run(0);
      for (std::size_t k = 1; k < o.modes.size(); ++k) {
        if (o.threads <= k) run(k);
      }
    }
    for (const std::exception_ptr& error : errors) {
      if (error) std::rethrow_exception(error);
    }
    io::Json records = io::Json::array();
    for (const PickingRunRecord& r : runs) records.push_back(picking_run_record_to_json(r));
    return records;
  };
  return e;
}

PickingExperimentResult picking_from_records(const PickingExperimentOptions& o, std::span<const SceneRecords> scenes) {
  PickingExperimentResult result;
  result.options = o;
  for (const SceneRecords& s : scenes) {
    const std::string path = "scene " + std::to_string(s.scene) + ".records";
    const io::Json& runs = io::require_array(s.records, path);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      result.records.push_back(picking_run_record_from_json(runs[i], io::path_index(path, i)));
      result.wall_time_s += result.records.back().wall_time_s;
    }
  }
  for (const pick::PickMode m : o.modes) {
    std::vector<double> times;
    for (const PickingRunRecord& r : result.records) {
      if (r.mode == m && r.metrics.attempts > 0) times.push_back(r.metrics.planning_time_mean_s);
    }
    result.by_mode.push_back(summarize_mode(m, result.records, times));
  }
  const auto multi = std::ranges::find(result.by_mode, pick::PickMode::multi, &PickingModeSummary::mode);
  const auto single = std::ranges::find(result.by_mode, pick::PickMode::single, &PickingModeSummary::mode);
  if (multi != result.by_mode.end() && single != result.by_mode.end() && single->pph.mean > 0.0) {
    result.pph_ratio = multi->pph.mean / single->pph.mean;
  }
  if (single != result.by_mode.end() && single->pph.mean > 0.0) {
    for (PickingModeSummary& s : result.by_mode) {
      if (s.mode != pick::PickMode::single) s.pph_over_single = s.pph.mean / single->pph.mean;
    }
  }
  return result;
}

PickingExperimentResult run_picking_experiment(const PickingExperimentOptions& o, const model::ObjectLibrary& library,
                                               const std::function<void(std::size_t, std::size_t)>& progress) {
  return picking_from_records(o, run_scenes(picking_scene_experiment(o, library), {.progress = progress}).scenes);
}

}  // namespace mog::experiments
