#pragma once
// Objects on the table, as an overhead camera reports them, and the gripper.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mog/geom/convex_polygon.hpp"
#include "mog/geom/pose2.hpp"
#include "mog/model/gripper.hpp"
#include "mog/model/object_shape.hpp"
#include "mog/model/pose_sigma.hpp"

namespace mog::model {

/// One object on the table. Copyable value type; the world footprint is derived from
/// shape and pose at construction.
class SceneObject {
 public:
  /// `X_WO` is the object's pose in the world (table) frame; throws
  /// std::invalid_argument when it is not finite (readers check that first, with paths).
  SceneObject(std::string id, ObjectShape shape, const geom::Pose2& X_WO);

  [[nodiscard]] const std::string& id() const { return id_; }
  [[nodiscard]] const ObjectShape& shape() const { return shape_; }
  [[nodiscard]] const geom::Pose2& pose() const { return X_WO_; }
  /// The footprint in the world frame.
  [[nodiscard]] const geom::ConvexPolygon& footprint() const { return footprint_W_; }

  /// What an observer (a camera's perception) says of its own estimate of this object:
  /// the pose's standard deviations, and how sure it is the object is there and of this
  /// shape, in [0, 1]. Absent for poses that are given, not observed.
  [[nodiscard]] const std::optional<PoseSigma>& pose_sigma() const { return pose_sigma_; }
  [[nodiscard]] const std::optional<double>& confidence() const { return confidence_; }
  /// Sets both (throws std::invalid_argument for a sigma or confidence that is negative,
  /// not finite, or a confidence above 1; readers check that first, with paths).
  void set_observation(std::optional<PoseSigma> sigma, std::optional<double> confidence);
  /// The same object (id, shape, observation data) at another pose.
  [[nodiscard]] SceneObject with_pose(const geom::Pose2& X_WO) const;

 private:
  std::string id_;
  ObjectShape shape_;
  geom::Pose2 X_WO_;
  geom::ConvexPolygon footprint_W_;
  std::optional<PoseSigma> pose_sigma_;
  std::optional<double> confidence_;
};

/// A validated scene: unique non-empty ids, sane poses, no two objects overlapping, a
/// valid gripper. Copyable value type.
class Scene {
 public:
  /// Validates and builds. Throws InputError with a path such as "objects[3].id".
  static Scene make(std::vector<SceneObject> objects, Gripper gripper = {});

  [[nodiscard]] std::span<const SceneObject> objects() const { return objects_; }
  [[nodiscard]] const SceneObject& object(std::size_t i) const { return objects_[i]; }
  [[nodiscard]] std::size_t size() const { return objects_.size(); }
  [[nodiscard]] const Gripper& gripper() const { return gripper_; }
  /// Index of the object with that id, or nullopt.
  [[nodiscard]] std::optional<std::size_t> find(std::string_view id) const;

 private:
  Scene(std::vector<SceneObject> objects, Gripper gripper)
      : objects_(std::move(objects)), gripper_(std::move(gripper)) {}
  std::vector<SceneObject> objects_;
  Gripper gripper_;
};

/// Wraps an angle to (-pi, pi].
double wrap_angle(double theta_rad);

}  // namespace mog::model
