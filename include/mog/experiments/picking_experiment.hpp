#pragma once
// The paper's picking experiment (sec. 7.4, Table 1) in the simulated cell: generated
// 33-object tables, each cleared once by the multi-object picking system and once by the
// single-object baseline, compared in success rate, percent picked and picks per hour.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <map>
#include <string>
#include <vector>

#include "mog/experiments/paper_table.hpp"
#include "mog/experiments/scene_runner.hpp"
#include "mog/experiments/statistics.hpp"
#include "mog/physics/picking_cell.hpp"
#include "mog/pick/picking.hpp"

namespace mog::experiments {

struct PickingExperimentOptions {
  std::size_t tables = 20;                  ///< the paper: 20 scenes
  std::uint64_t seed = 2022;                ///< table k is paper_table(seed + k); its runs use seed + k too
  std::vector<pick::PickMode> modes{pick::PickMode::multi, pick::PickMode::single};
  pick::PickingOptions picking;             ///< everything but mode and seed, shared by both modes
  physics::CellOptions cell = physics::default_cell_options();
  PaperTableOptions table;
  std::size_t threads = 1;                  ///< a table's modes at once (up to 2); the results do not change
};

/// What an experiment keeps of one attempt: enough to set predicted landings against
/// observed ones and to take the median planning time.
struct PickingAttemptSummary {
  std::optional<double> landing_risk;  ///< the planner's, when it was told a pose sigma
  bool landed = false;                 ///< the open jaws came down on an object
  bool landing_limit_lifted = false;   ///< no group had a grasp within the landing limit
  double planning_time_s = 0.0;
  std::size_t group_size = 0;          ///< objects of the group planned (a push's: it gathers); 0: not recorded
  bool push = false;                   ///< a push, not a grasp
};

/// One run: one mode on one table.
struct PickingRunRecord {
  std::size_t table = 0;
  pick::PickMode mode = pick::PickMode::multi;
  pick::PickingMetrics metrics;
  pick::StopReason stop = pick::StopReason::table_clear;
  std::size_t objects_left = 0;
  std::size_t fell_off = 0;
  /// Failed attempts by their failure kind (physics::to_string(FailureKind)); records
  /// written before the kinds counted "outcome: reason" with the ids taken out.
  std::map<std::string, std::size_t> failures;
  double wall_time_s = 0.0;
  /// Every attempt, in order (empty in records written before they were kept).
  std::vector<PickingAttemptSummary> attempts;
};

/// Attempts whose predicted landing risk fell in [lo, hi), and how many landed.
struct LandingBin {
  double lo = 0.0;
  double hi = 0.0;
  std::size_t attempts = 0;
  double predicted_sum = 0.0;  ///< sum of the predicted risks: the landings expected
  std::size_t landed = 0;
};

/// The bins of the calibration: [0, 0.001), [0.001, 0.01), [0.01, 0.05), [0.05, 0.2),
/// [0.2, 1] (the last includes 1).
inline constexpr std::array<double, 6> kLandingBinEdges{0.0, 0.001, 0.01, 0.05, 0.2, 1.0};

/// Per mode, over the tables.
struct PickingModeSummary {
  pick::PickMode mode = pick::PickMode::multi;
  std::size_t tables = 0;
  Summary success_rate_percent;   ///< per table
  Summary picked_percent;
  Summary pph;
  Summary attempts;
  Summary planning_time_s;        ///< each table's mean planning time per attempt
  std::size_t attempts_total = 0;
  std::size_t successful_attempts = 0;
  std::size_t objects_picked = 0;
  double objects_per_successful_attempt = 0.0;  ///< over every table
  std::map<std::string, std::size_t> failures;  ///< summed over the tables
  std::size_t tables_cleared = 0;
  /// Planning time of every attempt of every table (s), when the records keep attempts.
  Summary attempt_planning_time_s;
  /// Attempts the planner gave a landing risk, by bin of it (kLandingBinEdges), and in all.
  std::vector<LandingBin> landing_calibration;
  LandingBin landing_total;
  std::size_t landings = 0;                    ///< attempts whose jaws landed on an object
  std::size_t landing_limit_lifted = 0;        ///< attempts planned without the landing limit
  /// Grasp attempts by the size of the group planned (index: objects; 0: not recorded).
  std::vector<std::size_t> group_sizes;
  Summary pushes;                  ///< per table
  Summary push_time_s;             ///< per table: planning and motion of its pushes
  /// Mean PPH over that of single, when single ran too (0 otherwise, and for single).
  double pph_over_single = 0.0;
};

struct PickingExperimentResult {
  PickingExperimentOptions options;
  std::vector<PickingRunRecord> records;        ///< by table, then mode
  std::vector<PickingModeSummary> by_mode;
  /// Mean PPH of multi over that of single (when both ran): the paper's 340.08 / 212.59.
  double pph_ratio = 0.0;
  double wall_time_s = 0.0;                    ///< the runs' wall times added up
};

/// The experiment on the scene runner (shards, resume, merge): scene k is table k, its
/// records the runs of every mode on it (modes at once when threads > 1).
SceneExperiment picking_scene_experiment(const PickingExperimentOptions& options, const model::ObjectLibrary& library);

/// The result from the records of the tables run (all, or a part).
PickingExperimentResult picking_from_records(const PickingExperimentOptions& options, std::span<const SceneRecords> scenes);

/// Runs the whole experiment in this process; `progress` (may be empty) is called after
/// each table with tables done and the total.
PickingExperimentResult run_picking_experiment(const PickingExperimentOptions& options, const model::ObjectLibrary& library,
                                               const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace mog::experiments
