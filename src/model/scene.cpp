#include "mog/model/scene.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "mog/geom/polygon_ops.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"
#include "scene_checks.hpp"

namespace mog::model {

namespace {

std::string object_path(std::size_t i) { return "objects[" + std::to_string(i) + "]"; }

std::string num(double v) { return format_number(v); }

// centre and radius of a disc around a polygon, for cheap pair rejection.
struct Disc {
  geom::Vec2 c;
  double r;
};

Disc bounding_disc(const geom::ConvexPolygon& p) {
  const geom::Vec2 c = p.centroid();
  double r = 0.0;
  for (const geom::Vec2& v : p.vertices()) r = std::max(r, geom::norm(v - c));
  return {c, r};
}

}  // namespace

namespace {

// a non-finite pose would make the world footprint an invalid polygon.
const geom::Pose2& finite_pose(const geom::Pose2& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
    throw std::invalid_argument("SceneObject: the pose must be finite");
  }
  return p;
}

}  // namespace

SceneObject::SceneObject(std::string id, ObjectShape shape, const geom::Pose2& X_WO)
    : id_(std::move(id)),
      shape_(std::move(shape)),
      X_WO_(finite_pose(X_WO)),
      footprint_W_(shape_.footprint.transformed(X_WO)) {}

void SceneObject::set_observation(std::optional<PoseSigma> sigma, std::optional<double> confidence) {
  const auto bad = [](double v) { return !std::isfinite(v) || v < 0.0; };
  if (sigma && (bad(sigma->xy_m) || bad(sigma->theta_rad))) {
    throw std::invalid_argument("SceneObject: a pose sigma must be finite and >= 0");
  }
  if (confidence && (bad(*confidence) || *confidence > 1.0)) {
    throw std::invalid_argument("SceneObject: a confidence must lie in [0, 1]");
  }
  pose_sigma_ = sigma;
  confidence_ = confidence;
}

SceneObject SceneObject::with_pose(const geom::Pose2& X_WO) const {
  SceneObject o(id_, shape_, X_WO);
  o.pose_sigma_ = pose_sigma_;
  o.confidence_ = confidence_;
  return o;
}

void validate_scene_parts(std::span<const SceneObject> objects, const Gripper& gripper) {
  validate_gripper(gripper, "gripper");
  if (objects.size() > kMaxSceneObjects) {
    throw InputError({}, "objects",
                     "has " + std::to_string(objects.size()) + " objects, at most " +
                         std::to_string(kMaxSceneObjects) + " are supported");
  }
  std::unordered_set<std::string_view> ids;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const SceneObject& o = objects[i];
    const std::string path = object_path(i);
    if (o.id().empty()) throw InputError({}, path + ".id", "must be a non-empty string");
    if (!ids.insert(o.id()).second) {
      throw InputError({}, path + ".id", "id \"" + o.id() + "\" is used by more than one object");
    }
    const geom::Pose2& p = o.pose();
    const double xs[3] = {p.x, p.y, p.theta};
    const double bounds[3] = {kMaxAbsCoordinate, kMaxAbsCoordinate, kMaxAbsAngle};
    for (std::size_t k = 0; k < 3; ++k) {
      if (!std::isfinite(xs[k]) || std::abs(xs[k]) > bounds[k]) {
        throw InputError({}, path + ".pose[" + std::to_string(k) + "]",
                         "must be a finite number with magnitude at most " + num(bounds[k]) +
                             (k < 2 ? " m" : " rad") + ", got " + num(xs[k]));
      }
    }
    validate_shape(o.shape(), path);
  }
}

std::vector<OverlappingPair> overlapping_pairs(std::span<const SceneObject> objects, double above_m) {
  std::vector<OverlappingPair> pairs;
  // a disc test first: most pairs are far apart.
  std::vector<Disc> discs;
  discs.reserve(objects.size());
  for (const SceneObject& o : objects) discs.push_back(bounding_disc(o.footprint()));
  for (std::size_t i = 0; i < objects.size(); ++i) {
    for (std::size_t j = i + 1; j < objects.size(); ++j) {
      if (geom::norm(discs[i].c - discs[j].c) >= discs[i].r + discs[j].r) continue;
      const geom::MinimumTranslation m =
          geom::minimum_translation(objects[i].footprint().vertices(), objects[j].footprint().vertices());
      if (m.depth_m > above_m) pairs.push_back({i, j, m});
    }
  }
  return pairs;
}

InputError overlap_error(std::span<const SceneObject> objects, const OverlappingPair& pair, const std::string& limit) {
  const std::size_t i = pair.first;
  const std::size_t j = pair.second;
  return InputError({}, object_path(j),
                    "object \"" + objects[j].id() + "\" overlaps object \"" + objects[i].id() + "\" (" +
                        object_path(i) + ") by " + num(pair.translation.depth_m) + " m" + limit);
}

Scene Scene::make(std::vector<SceneObject> objects, Gripper gripper) {
  validate_scene_parts(objects, gripper);
  const std::vector<OverlappingPair> pairs = overlapping_pairs(objects, kOverlapTolerance);
  if (!pairs.empty()) throw overlap_error(objects, pairs.front(), {});
  return Scene(std::move(objects), std::move(gripper));
}

std::optional<std::size_t> Scene::find(std::string_view id) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].id() == id) return i;
  }
  return std::nullopt;
}

double wrap_angle(double theta_rad) {
  constexpr double pi = std::numbers::pi;
  double t = std::remainder(theta_rad, 2.0 * pi);  // in [-pi, pi]
  if (t <= -pi) t += 2.0 * pi;
  return t;
}

}  // namespace mog::model
