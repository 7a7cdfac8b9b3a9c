#pragma once
// The two necessary conditions of a frictionless multi-object push-grasp (paper, sec. 5)
// and the collision check, evaluated without simulation.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "mog/geom/tolerances.hpp"
#include "mog/grasp/grasp.hpp"
#include "mog/model/scene.hpp"

namespace mog::grasp {

/// Why a grasp is rejected, in the order the checks apply; `admissible` passes all.
enum class Reason : std::uint8_t {
  admissible,
  collision,  ///< a jaw of the open gripper overlaps an object (any object of the scene)
  too_wide,   ///< the group's h_fmin exceeds the opening: no grasp of it can succeed
  area,       ///< some group object does not reach into S (eq. 10 fails)
  diameter,   ///< h0 < h_fmin (eq. 8 fails)
};

/// "admissible", "collision", "too_wide", "area", "diameter".
std::string_view to_string(Reason reason);

/// The conditions at one grasp. Lengths in m, areas in m^2.
struct ConditionResult {
  bool collision = false;
  double total_area = 0.0;  ///< A_T: sum of the group's intersection areas with S
  double h0 = 0.0;          ///< initial multi-object diameter (eq. 4); 0 when S is empty
  /// b_l, b_r of eq. 4: distance from the left / right jaw's inner face to the nearest
  /// non-empty o_i along the closing axis; the opening when every o_i is empty.
  double b_left = 0.0;
  double b_right = 0.0;
  bool area_ok = false;     ///< every group object has A_i > 0
  bool diameter_ok = false; ///< h0 >= h_fmin
  Reason reason = Reason::admissible;
};

/// A jaw of the open gripper overlapping an object by less than this (m) is grazing
/// contact, not a collision: 1 um, far below pose accuracy.
inline constexpr double kCollisionTolerance = 1e-6;

/// An intersection area at most this (m^2) counts as empty: 1e-12 m^2 (1 um^2), so an
/// object that merely touches S does not satisfy eq. 10.
inline constexpr double kAreaTolerance = 1e-12;

/// Which necessary conditions decide admissibility. frictionless: both, the paper's
/// (too_wide, area, diameter). frictional: the area condition alone, because with
/// friction between objects the diameter condition is not necessary: groups side by side
/// across the closing axis are held by friction (measured: docs/design.md, "Frictional
/// grasps"). ConditionResult still reports h0 and diameter_ok.
enum class ConditionSet : std::uint8_t { frictionless, frictional };

/// Evaluates grasps on one scene and one group of its objects. Holds references to the
/// scene, which must outlive it; read-only after construction, so one evaluator may be
/// shared by threads. evaluate() does not allocate.
class GraspEvaluator {
 public:
  /// `group` holds scene indices, each at most once, not empty (asserted; callers
  /// validate ids at the boundary).
  GraspEvaluator(const model::Scene& scene, std::vector<std::size_t> group, ConditionSet conditions = ConditionSet::frictionless);

  [[nodiscard]] const model::Scene& scene() const { return *scene_; }
  [[nodiscard]] std::span<const std::size_t> group() const { return group_; }
  /// h_fmin = sum over the group of each object's minimum final diameter (eq. 6-7), m.
  [[nodiscard]] double h_fmin() const { return h_fmin_; }
  [[nodiscard]] bool too_wide() const { return h_fmin_ > scene_->gripper().opening_m; }
  [[nodiscard]] ConditionSet conditions() const { return conditions_; }

  /// The conditions at `g`. `areas` (one per group object, in group order) receives A_i
  /// when given; it must have group().size() elements.
  ConditionResult evaluate(const Grasp& g, std::span<double> areas = {}) const;

  /// Scene indices of the objects a jaw of the open gripper overlaps at `g`.
  [[nodiscard]] std::vector<std::size_t> colliding_objects(const Grasp& g) const;

 private:
  struct Body {
    std::span<const geom::Vec2> vertices_W;
    geom::Vec2 center_W;
    double radius;
  };
  bool jaw_overlaps(const Body& b, geom::Vec2 c, geom::Vec2 axis) const;

  const model::Scene* scene_;
  std::vector<std::size_t> group_;
  std::vector<Body> bodies_;  // one per scene object
  std::vector<std::size_t> others_;  // the scene objects not in the group
  double h_fmin_ = 0.0;
  ConditionSet conditions_ = ConditionSet::frictionless;
};

}  // namespace mog::grasp
