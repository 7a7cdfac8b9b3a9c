#pragma once
// The landing risk of a grasp: the probability that an open jaw comes down on an object
// because the object's true pose is not the observed one. Each object's pose error is
// normal (x, y and the rotation about its footprint's centroid, independent), of its own
// pose sigma or the scene-wide one. Computed exactly for the translation (the Gaussian
// mass of a Minkowski sum, geom/gaussian_mass.hpp) and by Gauss-Hermite quadrature over
// the rotation; no simulation (docs/design.md, "Landing risk").

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "mog/geom/vec2.hpp"
#include "mog/grasp/candidates.hpp"
#include "mog/grasp/grasp.hpp"
#include "mog/model/pose_sigma.hpp"
#include "mog/model/scene.hpp"

namespace mog::grasp {

/// The pose sigma of an object: its own (an observer's estimate of it), else
/// `scene_wide`, else exact.
model::PoseSigma object_pose_sigma(const model::SceneObject& object, const std::optional<model::PoseSigma>& scene_wide);

/// Whether any object's pose is uncertain: `scene_wide` is given and not exact, or some
/// object carries a sigma that is not exact. Without that, every landing risk is 0 or 1.
bool has_pose_uncertainty(const model::Scene& scene, const std::optional<model::PoseSigma>& scene_wide);

/// The open gripper's jaws (grasp.hpp: the left one lies on the +theta side).
enum class Jaw : std::uint8_t { left, right };

/// Rotation nodes of the quadrature (Gauss-Hermite, 9 nodes: exact for polynomials of
/// the rotation up to degree 17).
inline constexpr std::size_t kRotationNodes = 9;

/// What one object contributes to a grasp's landing risk.
struct ObjectLanding {
  std::size_t object = 0;  ///< scene index
  double left = 0.0;       ///< probability that its true footprint reaches under the left jaw
  double right = 0.0;      ///< ... under the right jaw
  /// Under either: min(1, left + right). The two are disjoint unless the object spans
  /// the whole opening, when the sum is an upper bound.
  double either = 0.0;
};

/// The landing risks of grasps on one scene. Holds a reference to the scene, which must
/// outlive it; read-only after construction, so it may be shared by threads; its
/// methods do not allocate, except by_object.
class LandingRisk {
 public:
  /// `scene_wide`: the pose error of objects without a sigma of their own (nullopt: exact).
  LandingRisk(const model::Scene& scene, const std::optional<model::PoseSigma>& scene_wide);

  /// The probability that some jaw of the open gripper at `g` lands on some object (its
  /// true footprint overlaps the jaw by more than the collision tolerance, as the
  /// picking cell decides): 1 - prod over the objects of (1 - either), the objects'
  /// errors being independent. In [0, 1]; with exact poses 1 for a grasp in collision
  /// and 0 otherwise.
  [[nodiscard]] double risk(const Grasp& g) const;

  /// P(object `i`'s true footprint reaches under `jaw` at `g`).
  [[nodiscard]] double probability(const Grasp& g, std::size_t i, Jaw jaw) const;

  /// The objects with a non-zero contribution at `g`, by scene index.
  [[nodiscard]] std::vector<ObjectLanding> by_object(const Grasp& g) const;

  [[nodiscard]] const model::Scene& scene() const { return *scene_; }

 private:
  struct Body {
    geom::Vec2 centroid_W;     // of the observed footprint
    double radius_m = 0.0;     // farthest vertex from the centroid: rotation keeps it
    model::PoseSigma sigma;
    std::size_t vertices = 0;
    std::size_t nodes = 0;     // 1 without rotation error
    std::array<double, kRotationNodes> weights{};
    // per node, the vertices' offsets from the centroid rotated by that node's angle
    // (world frame): nodes x vertices, node-major.
    std::vector<geom::Vec2> offsets_W;
  };
  [[nodiscard]] double body_probability(const Body& b, geom::Vec2 center, geom::Vec2 axis, Jaw jaw) const;

  const model::Scene* scene_;
  std::vector<Body> bodies_;
};

/// Sets landing_risk of the candidates of `set`: the collision-free ones (all, or only
/// the admissible ones, which are all a filtering planner simulates) and, with
/// `colliding`, the colliding ones too.
void set_landing_risks(const LandingRisk& risk, CandidateSet& set, bool admissible_only, bool colliding = false);

}  // namespace mog::grasp
