#pragma once
// A reference set of physics verdicts: checks (scene, group, grasp) on protocol scenes
// with what the simulator answered when they were recorded. Re-simulating them after a
// change to the physics or the planner measures how many verdicts changed
// (docs/physics.md, "The reference set of verdicts"). The set is stored as JSON lines:
// a header, one line per scene (a scene document), one line per check.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mog/experiments/protocol_run.hpp"
#include "mog/grasp/candidates.hpp"
#include "mog/io/json_read.hpp"
#include "mog/physics/grasp_simulator.hpp"

namespace mog::experiments {

/// Why a check is in the set.
enum class CheckPick : std::uint8_t {
  /// Admissible for the whole scene, best ranked first: what GP simulates.
  admissible,
  /// Collision-free, fails the area condition: what Rand-Phys and Rank-Phys simulate too.
  area,
  /// Collision-free, passes the area condition, fails the diameter condition (h0 < h_fmin).
  diameter,
  /// Admissible for a sub-group (the first two objects of the row; the first object of a
  /// two-object row): the simulator then models only the objects around it.
  subgroup,
  /// The open jaws overlap an object: decided before any simulation.
  colliding,
};

/// "admissible", "area", "diameter", "subgroup", "colliding".
std::string_view to_string(CheckPick p);
std::optional<CheckPick> parse_check_pick(std::string_view text);

/// A coarse class of a simulation's outcome, from its verdict and failure kind.
enum class OutcomeClass : std::uint8_t {
  success,
  escaped,        ///< a group object left the closed jaws' region
  not_in_line,    ///< the jaws closed below h_fmin - tolerance: no line equilibrium
  not_lifted,     ///< a group object stayed behind when the gripper rose
  jaws_land,      ///< the open jaws overlap an object
  out_of_reach,   ///< a group object is not in the simulator's model
  inconclusive,   ///< the simulation went wrong (no statement about the grasp)
  other,          ///< a failure of a kind none of the above is
};

/// "success", "escaped", "not_in_line", "not_lifted", "jaws_land", "out_of_reach",
/// "inconclusive", "other".
std::string_view to_string(OutcomeClass c);
std::optional<OutcomeClass> parse_outcome_class(std::string_view text);

/// The class of a simulation result: inconclusive and success by the verdict, failures by
/// their physics::FailureKind.
OutcomeClass classify_outcome(const physics::SimulationResult& r);

/// What one check gave.
struct CheckOutcome {
  physics::Verdict verdict = physics::Verdict::inconclusive;
  OutcomeClass outcome = OutcomeClass::inconclusive;
  /// The simulator's reason; stored in the file only for inconclusive and other outcomes.
  std::string reason;
  double final_gap_m = 0.0;       ///< between the inner jaw faces at rest (0 when not simulated)
  std::vector<std::size_t> held;  ///< scene indices of the objects lifted, ascending
};

/// One recorded check.
struct ReferenceCheck {
  std::size_t objects = 0;  ///< object count of the scene
  std::size_t scene = 0;    ///< index of the scene among the protocol scenes of that count
  std::vector<std::size_t> group;  ///< scene indices
  CheckPick pick = CheckPick::admissible;
  /// Position of the candidate in the group's ranked collision-free candidates (GP's
  /// order); for colliding picks, in the colliding candidates (generation order).
  std::size_t rank = 0;
  grasp::Grasp grasp;       ///< exactly as simulated
  CheckOutcome recorded;
};

/// One protocol scene of the set.
struct ReferenceScene {
  std::size_t objects = 0;
  std::size_t index = 0;  ///< among the protocol scenes of that count
  model::Scene scene;
};

/// How a set is drawn. Per scene: the best `admissible_per_scene` admissible candidates
/// in GP's order and a few more spread over the rest of them, then collision-free
/// non-admissible and colliding candidates evenly spread over their lists, then the best
/// admissible ones of the sub-group.
struct VerdictReferenceOptions {
  /// The scenes (10 shape draws x 4 placements per object count), the candidates and
  /// the physics of the recording.
  ProtocolRun run{10, 4};
  std::size_t admissible_per_scene = 4;
  /// Admissible candidates further down GP's order, spread over the rest of them (GP
  /// reaches them on scenes where the best ones fail).
  std::size_t admissible_spread_per_scene = 2;
  std::size_t area_per_scene = 1;  /// nearly all escape: one per scene is enough
  std::size_t diameter_per_scene = 2;
  std::size_t subgroup_per_scene = 1;
  std::size_t colliding_per_scene = 1;
};

/// A recorded set.
struct VerdictReference {
  std::uint64_t seed = 0;
  std::size_t combinations = 0;
  std::size_t scenes_per_combination = 0;
  physics::SuccessCriterion criterion = physics::SuccessCriterion::lift;
  std::size_t positions = 0;     ///< candidate grid of the recording (N_p)
  std::size_t orientations = 0;  ///< (N_theta)
  std::vector<ReferenceScene> scenes;
  std::vector<ReferenceCheck> checks;

  /// The scene of a check; nullptr when the set has no such scene.
  [[nodiscard]] const ReferenceScene* find_scene(std::size_t objects, std::size_t index) const;
};

/// Progress: (done, total) in checks.
using VerdictProgress = std::function<void(std::size_t, std::size_t)>;

/// Draws the checks and simulates them. Deterministic for the options, whatever the
/// thread count.
VerdictReference record_verdict_reference(const VerdictReferenceOptions& options, const model::ObjectLibrary& library,
                                          const VerdictProgress& progress = {});

/// What a simulation gave, as a check's outcome (held objects ascending).
CheckOutcome check_outcome(const physics::SimulationResult& r);

/// A simulator of the check's scene focused on the check's group, built as the planner
/// builds it. The criterion of `physics` is used as given.
std::unique_ptr<physics::GraspSimulator> make_check_simulator(const VerdictReference& reference,
                                                              const ReferenceCheck& check,
                                                              const physics::PhysicsOptions& physics);

/// Indices of the checks whose scene index is a multiple of `scene_stride` (1: all).
std::vector<std::size_t> verdict_subset(const VerdictReference& reference, std::size_t scene_stride);

/// Re-simulates the checks `indices` of the set with `physics` (the recorded criterion
/// replaces its criterion), one simulator per scene and group, built as the planner
/// builds it (focused on the group). Outcomes in the order of `indices`.
std::vector<CheckOutcome> replay_verdicts(const VerdictReference& reference, std::span<const std::size_t> indices,
                                          const physics::PhysicsOptions& physics, std::size_t threads = 1,
                                          const VerdictProgress& progress = {});

/// A check whose outcome changed.
struct VerdictDifference {
  std::size_t check = 0;  ///< index into the set's checks
  CheckOutcome now;
  bool verdict_differs = false;
  bool class_differs = false;
  bool held_differs = false;
};

/// Agreement of re-simulated outcomes with the recorded ones. Agreement is equal
/// verdicts; classes, held objects and gaps are reported beside it.
struct VerdictComparison {
  struct Group {
    std::string key;  ///< an object count ("2".."7") or a pick ("admissible", ...)
    std::size_t checks = 0;
    std::size_t agree = 0;
  };
  std::size_t checks = 0;
  std::size_t verdict_agree = 0;
  std::size_t class_agree = 0;
  std::size_t held_agree = 0;
  double max_gap_difference_m = 0.0;  ///< over checks simulated both times
  std::size_t gap_differs_over_0_1mm = 0;
  /// confusion[recorded][now], verdicts in the order success, failure, inconclusive.
  std::array<std::array<std::size_t, 3>, 3> confusion{};
  std::vector<Group> by_objects;
  std::vector<Group> by_pick;
  /// Every check whose verdict, class or held objects changed, in set order.
  std::vector<VerdictDifference> differences;

  /// verdict_agree / checks (1 when there are no checks).
  [[nodiscard]] double agreement() const;
};

/// Compares outcomes `now` of the checks `indices` (as replay_verdicts returns them).
VerdictComparison compare_verdicts(const VerdictReference& reference, std::span<const std::size_t> indices,
                                   std::span<const CheckOutcome> now);

/// The set as JSON lines (about 0.2 kB per check): a header line {"mog_verdicts": 1,
/// seed, combinations, scenes_per_combination, criterion, positions, orientations,
/// scenes, checks}, then {"scene": [objects, index], "document": scene} per scene, then
/// {"check": [objects, index], group, pick, rank, grasp [x, y, theta], verdict, class,
/// gap_mm, held, reason (inconclusive and other only)} per check. Numbers round-trip
/// exactly, except gap_mm (rounded to 0.1 um).
std::string verdict_reference_to_jsonl(const VerdictReference& reference);

/// Parses a set written by verdict_reference_to_jsonl. Throws InputError naming `source`,
/// the line and field, and the value.
VerdictReference parse_verdict_reference(std::string_view text, const std::string& source,
                                         const model::ObjectLibrary& library);

/// The set's composition: checks per pick and class, per object count, scenes.
io::Json verdict_reference_summary_to_json(const VerdictReference& reference);

/// The comparison: agreement overall, per object count and per pick, the confusion table,
/// class, held and gap agreement, and every difference with its check.
io::Json verdict_comparison_to_json(const VerdictReference& reference, const VerdictComparison& comparison);

}  // namespace mog::experiments
