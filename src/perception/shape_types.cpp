#include "mog/perception/shape_types.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mog/geom/polygon_ops.hpp"

namespace mog::perception {

namespace {

using geom::Vec2;

// The largest order m such that the rotation by 2 pi / m about the origin maps every
// vertex to within kPerceivedSymmetryTolerance of a vertex (the camera's resolution).
int symmetry_of(std::span<const Vec2> ring) {
  const std::size_t n = ring.size();
  for (std::size_t m = n; m >= 2; --m) {
    if (n % m != 0) continue;
    const double a = 2.0 * std::numbers::pi / static_cast<double>(m);
    const double c = std::cos(a);
    const double s = std::sin(a);
    bool all = true;
    for (std::size_t i = 0; i < n && all; ++i) {
      const Vec2 r{c * ring[i].x - s * ring[i].y, s * ring[i].x + c * ring[i].y};
      double nearest = 1e9;
      for (const Vec2 q : ring) nearest = std::min(nearest, geom::norm(r - q));
      all = nearest <= kPerceivedSymmetryTolerance;
    }
    if (all) return static_cast<int>(m);
  }
  return 1;
}

}  // namespace

double ShapeType::period_rad() const { return 2.0 * std::numbers::pi / static_cast<double>(symmetry); }

geom::Pose2 ShapeType::member_pose(std::size_t m, const geom::Pose2& X_WT) const {
  return geom::compose(X_WT, type_from_member[m]);
}

std::size_t add_to_types(std::vector<ShapeType>& types, const model::ObjectShape& s) {
  for (std::size_t k = 0; k < types.size(); ++k) {
    if (!model::same_type(types[k].members.front(), s)) continue;
    const Vec2 c = s.footprint.centroid();
    types[k].members.push_back(s);
    types[k].type_from_member.push_back({-c.x, -c.y, 0.0});
    return k;
  }
  const Vec2 c = s.footprint.centroid();
  ShapeType t{.members = {s},
              .type_from_member = {{-c.x, -c.y, 0.0}},
              .footprint = s.footprint.transformed({-c.x, -c.y, 0.0}),
              .height_m = s.height_m,
              .color = s.color};
  t.symmetry = symmetry_of(t.footprint.vertices());
  for (const Vec2 v : t.footprint.vertices()) t.radius_m = std::max(t.radius_m, geom::norm(v));
  types.push_back(std::move(t));
  return types.size() - 1;
}

std::vector<ShapeType> shape_types(std::span<const model::ObjectShape> shapes) {
  std::vector<ShapeType> types;
  for (const model::ObjectShape& s : shapes) add_to_types(types, s);
  return types;
}

std::size_t find_type(std::span<const ShapeType> types, const std::string& name) {
  for (std::size_t i = 0; i < types.size(); ++i) {
    for (const model::ObjectShape& m : types[i].members) {
      if (m.name == name) return i;
    }
  }
  return types.size();
}

}  // namespace mog::perception
