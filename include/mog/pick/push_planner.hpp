#pragma once
// Pushes that gather a cluster before a multi-object grasp (the multi+push mode,
// docs/picking.md, "Pushes"): when the grasp planned now takes fewer objects than its
// cluster holds, pushes that bring another of the cluster's objects against one of its
// neighbours are simulated in the planner's own world, the cluster's grasps are counted
// again on what each leaves, and the push that saves more time in grasps than it takes
// is made first.

#include <cstddef>
#include <optional>
#include <vector>

#include "mog/grasp/grasp.hpp"
#include "mog/model/scene.hpp"
#include "mog/physics/picking_cell.hpp"
#include "mog/pick/object_groups.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::pick {

/// A push's time and how pushes are searched.
struct PushOptions {
  /// The arm's time of a push besides its straight move (s): over the start and down with
  /// the jaws closed, then up out of the camera's view; the grasp's approach and retreat
  /// without the closing, lift, carry and release (docs/picking.md, "Pushes").
  double fixed_time_s = 4.0;
  /// The straight move's speed for its time (m/s): the plant's push speed
  /// (physics::CellOptions::push_speed_mps).
  double speed_mps = 0.1;
  /// Pushes simulated per step at most.
  std::size_t max_candidates = 12;
  /// Pushes in a row at most, before a grasp must be made.
  std::size_t max_in_a_row = 2;
  /// The pushing face comes down this far from the pushed object (m).
  double clearance_m = 0.003;
  /// The pushed object stops this short of the one it is pushed against (m).
  double stop_short_m = 0.001;
  /// Objects whose centres are chained this close form the cluster a push gathers (m):
  /// beyond the 2F-85's 75 mm opening, so that an object alone beyond it can be pushed to
  /// a neighbour; 0.1 m measured best of 0.075, 0.1 and 0.15 (docs/picking.md).
  double reach_m = 0.1;
  /// A lone object (none other within reach_m) this close to a cluster's object joins the
  /// cluster, so that it can be pushed to it (m; 0: none). Measured in docs/picking.md.
  double gather_reach_m = 0.2;
};

/// fixed_time_s + length / speed_mps.
double push_time_s(const PushOptions& options, const physics::Push& push);

/// Throws std::invalid_argument for options out of range (times and distances finite and
/// non-negative, speed positive, at least one candidate).
void validate_push_options(const PushOptions& options);

/// The grasp that would be made now, for the comparison.
struct GraspNow {
  ObjectGroup group;           ///< scene indices
  double motion_time_s = 0.0;  ///< a grasp's motion time
  /// The grasp planned for the group, if any: pushes onto its closing axis are tried first.
  std::optional<grasp::Grasp> grasp;
};

/// A push worth making.
struct PushChoice {
  physics::Push push;
  std::size_t pushed = 0;                 ///< scene index of the object pushed
  std::vector<std::size_t> group_after;  ///< scene indices of the group graspable after it
  double success_after = 1.0;            ///< that grasp's predicted success
  /// Grasps to clear the cluster: grasping the group now, then its rest in the fewest
  /// grasps; and in the fewest grasps on the table the push leaves.
  std::size_t grasps_now = 0;
  std::size_t grasps_after = 0;
  /// The expected time it saves: success_after x (grasps_now - grasps_after) x the
  /// motion time, less the push's time (s); positive.
  double time_saved_s = 0.0;
};

/// What the search did.
struct PushSearch {
  std::optional<PushChoice> choice;
  std::size_t candidates = 0;   ///< pushes generated
  /// of those, not simulated: the table each aims at (the pushed object moved the push's
  /// travel, nothing else moved) needs no fewer grasps than grasping now
  std::size_t not_aimed = 0;
  std::size_t simulated = 0;    ///< of those, simulated
  std::size_t grasp_plans = 0;  ///< groups planned on the pushed tables
  double planning_time_s = 0.0;
};

/// The table push `p` of object `o` aims at: `o` moved the push's travel along it (the
/// push's length less clearance_m, the gap its pushing face starts behind the object),
/// every other object where it lies, indices as in `seen`; nullopt when `o` there would
/// overlap another object, which the push would then move too (only a simulation can
/// place both). plan_push simulates no push whose aimed table needs as many grasps as
/// grasping now.
std::optional<model::Scene> aimed_table(const model::Scene& seen, std::size_t o, const physics::Push& p,
                                        const PushOptions& options);

/// The cluster a push gathers: the objects whose centres are chained within
/// options.reach_m of each other, holding every object of `group` (sorted), and every
/// lone object (no other centre within reach_m) within options.gather_reach_m of one of
/// them; `group` alone when its objects are not chained.
ObjectGroup push_cluster(const model::Scene& seen, const ObjectGroup& group, const PushOptions& options);

/// The pushes of the push cluster holding `group`: for each object of the cluster outside the group and each
/// of its two nearest cluster neighbours, the straight push along the line of their
/// centres that stops the object `stop_short_m` short of the neighbour, starting
/// `clearance_m` behind it. Nearest pushed objects first, at most max_candidates.
std::vector<physics::Push> push_candidates(const model::Scene& seen, const ObjectGroup& group, const PushOptions& options,
                                           std::vector<std::size_t>* pushed = nullptr);

/// The pushes that bring an object of the push cluster outside `group` onto the closing
/// axis of `grasp`, just beyond the group's end on the object's side, where the group and
/// the object side by side fit between the open jaws: each from `clearance_m` behind the
/// object, straight to where its centre lies on the axis `stop_short_m` from the group's
/// extent. Objects nearest the grasp's centre first, at most max_candidates.
std::vector<physics::Push> axis_push_candidates(const model::Scene& seen, const ObjectGroup& group,
                                                const grasp::Grasp& grasp, const PushOptions& options,
                                                std::vector<std::size_t>* pushed = nullptr);

/// The pushes that bring an object of the push cluster outside `group` onto the axis
/// along the object's own narrowest direction (geom::narrowest_direction) through the
/// mean of the group's centres, just beyond the group's end on the object's side, where
/// the two fit between the open jaws: so that the object comes to lie face on to a grasp
/// closing across it. Otherwise as axis_push_candidates; objects nearest that mean first.
std::vector<physics::Push> face_push_candidates(const model::Scene& seen, const ObjectGroup& group,
                                                const PushOptions& options, std::vector<std::size_t>* pushed = nullptr);

/// Searches the candidates (docs/picking.md, "Pushes"): axis_push_candidates of now.grasp
/// when it is given, then face_push_candidates, then push_candidates, at most
/// max_candidates in all. Grasping now costs one grasp
/// and then the fewest-grasps cover of the rest of the cluster (pick/clearing_cover.hpp,
/// on the analytic stage's predictions). Each candidate is simulated in a MuJoCo cell of
/// `seen` with `physics` (the planner's world, not the plant's), the cluster is covered
/// again on the table it leaves, and the cover's largest group holding the pushed object
/// (else its largest) is planned there. The push that saves the most expected time,
/// success x grasps saved x motion time - its own time, is chosen when that is positive.
/// Nothing is chosen when the cluster holds no more than the group. Deterministic.
PushSearch plan_push(const model::Scene& seen, const GraspNow& now, const plan::PlannerOptions& planner,
                     const physics::PhysicsOptions& physics, const PushOptions& options);

}  // namespace mog::pick
