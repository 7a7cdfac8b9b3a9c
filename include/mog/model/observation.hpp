#pragma once
// Observed scenes: poses from a camera, where objects that touch on the table may
// overlap a little in the estimate. resolve_observation accepts overlaps up to a
// penetration tolerance and separates them by the smallest translation of the poses
// before anything else sees the scene (docs/design.md, "Observations").

#include <cstddef>
#include <vector>

#include "mog/geom/pose2.hpp"
#include "mog/model/gripper.hpp"
#include "mog/model/pose_noise.hpp"
#include "mog/model/scene.hpp"

namespace mog::model {

/// The overlap tolerance (m) that accepts at least 99 % of observations of the paper's
/// protocol scenes (objects 1 mm apart) at pose noise `sigma`:
/// kToleranceSigmas * sqrt(2 sigma_xy^2 + 2 (kToleranceLeverArm sigma_theta)^2), the
/// spread of the relative displacement of two neighbours along their contact normal,
/// and never below kOverlapTolerance. Measured in docs/design.md.
double overlap_tolerance_for(const PoseSigma& sigma);

/// The overlap tolerance (m) of a pair of objects whose poses have errors `a` and `b`
/// (independent): kToleranceSigmas * sqrt(a_xy^2 + b_xy^2 + kToleranceLeverArm^2
/// (a_theta^2 + b_theta^2)), never below kOverlapTolerance; for a = b it is
/// overlap_tolerance_for(a).
double overlap_tolerance_for(const PoseSigma& a, const PoseSigma& b);

/// Multiple of the relative displacement's standard deviation accepted (see above).
inline constexpr double kToleranceSigmas = 3.0;
/// Lever arm of a yaw error (m): half the 50 mm plates, the paper's longest objects.
inline constexpr double kToleranceLeverArm = 0.025;

/// Largest overlap tolerance accepted (m): 0.1 m, the tolerance of the largest sigma
/// (kMaxPoseSigmaXy, kMaxPoseSigmaTheta); more is a unit mistake.
inline constexpr double kMaxOverlapTolerance = 0.1;

/// How an observation becomes a scene.
struct ObservationOptions {
  /// Pairs overlapping by more than this (m, the minimum translation that separates them)
  /// are rejected; up to it they are separated. Default: overlap_tolerance_for of
  /// kCameraPoseSigma, about 4.6 mm.
  double overlap_tolerance_m = overlap_tolerance_for(kCameraPoseSigma);
  /// A pair in which an object carries a pose sigma of its own (an observer's estimate,
  /// SceneObject::pose_sigma) may instead overlap by overlap_tolerance_for(the two
  /// objects' sigmas), an object without one counting as `pose_sigma`. false: every pair
  /// gets overlap_tolerance_m (a tolerance given explicitly).
  bool object_sigmas = true;
  /// The pose error of objects without a sigma of their own, for such pairs (the one
  /// overlap_tolerance_m follows from; kCameraPoseSigma by default).
  PoseSigma pose_sigma = kCameraPoseSigma;
  /// A pair overlapping by at most this (m) touches and is left alone: 1 nm, rounding.
  double touch_tolerance_m = 1e-9;
  /// Separated pairs end this far apart (m) along their separating axis, so the
  /// simulator starts without contact between them: 1 um, far below pose accuracy.
  double clearance_m = 1e-6;
  /// Rounds of (find overlaps, solve) before giving up: moving an object may push it into
  /// a third one, which the next round separates.
  std::size_t max_rounds = 50;
};

/// A pair of objects (scene indices, first < second) that overlapped as observed.
struct ObservedOverlap {
  std::size_t first = 0;
  std::size_t second = 0;
  double depth_m = 0.0;  ///< the minimum translation that separates them, m
};

/// One object the resolution moved. The yaw is kept; only the position changes.
struct PoseAdjustment {
  std::size_t index = 0;   ///< scene index
  geom::Pose2 observed;    ///< X_WO as observed
  geom::Pose2 resolved;    ///< X_WO in the resolved scene
  double distance_m = 0.0; ///< length of the translation, m
};

/// A resolved observation: the scene and what was changed to make it.
struct ResolvedObservation {
  Scene scene;                              ///< no two objects overlap (beyond touch_tolerance)
  std::vector<ObservedOverlap> overlaps;    ///< as observed, ordered by (first, second)
  std::vector<PoseAdjustment> adjustments;  ///< objects moved, by index; empty when none overlapped
  double max_adjustment_m = 0.0;            ///< the largest distance_m, 0 when none
  std::size_t rounds = 0;                   ///< solve rounds used, 0 when none overlapped
};

/// Validates like Scene::make (ids, poses, shapes, gripper), except that objects may
/// overlap by up to options.overlap_tolerance_m (or their pair's tolerance, above); then separates every overlapping pair
/// by the smallest adjustment of the positions: the translations d_i minimising
/// sum |d_i|^2 such that each overlapping pair (i, j) is apart along its separating axis
/// n_ij (the direction of its minimum translation): n_ij . (d_j - d_i) >= depth_ij +
/// clearance. That quadratic program is solved exactly (Hildreth's dual coordinate
/// ascent); pairs that the moves push into contact get their own constraint in the next
/// round. Objects that overlap nothing do not move, and a scene without overlaps comes
/// back unchanged. Deterministic.
///
/// Throws InputError: the paths and messages of Scene::make; a pair beyond the tolerance
/// as "objects[j]: object "b" overlaps object "a" (objects[i]) by D m, more than the
/// overlap tolerance of T m"; and objects that cannot be separated in max_rounds.
ResolvedObservation resolve_observation(std::vector<SceneObject> objects, Gripper gripper = {},
                                        const ObservationOptions& options = {});

/// Tables that could lie behind an observation: `copies` copies of `scene` with each
/// object's pose moved by one draw of its own pose sigma (SceneObject::pose_sigma, an
/// observer's estimate of it) or else of `sigma` (as perturb_objects, three draws per
/// object, copy after copy, from `seed`) and the overlaps this makes separated
/// (resolve_observation without a tolerance). A draw whose objects cannot be separated
/// is drawn again; after 100 such draws the scene itself stands in. Deterministic.
std::vector<Scene> perturbed_scenes(const Scene& scene, const PoseSigma& sigma, std::size_t copies, std::uint64_t seed);

}  // namespace mog::model
