#include "mog/perception/shape_types.hpp"

#include <cmath>
#include <numbers>

#include "mog/geom/polygon_ops.hpp"

namespace mog::perception {

namespace {

using geom::Vec2;

std::vector<Vec2> centred(const geom::ConvexPolygon& p, Vec2 c) {
  std::vector<Vec2> out;
  for (const Vec2 v : p.vertices()) out.push_back(v - c);
  return out;
}

Vec2 rotated(Vec2 v, double a) {
  const double c = std::cos(a);
  const double s = std::sin(a);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// The rotation putting centred ring b onto centred ring a with b's vertex k on a's
// vertex 0, when every vertex then matches.
bool matches_with_shift(std::span<const Vec2> a, std::span<const Vec2> b, std::size_t k, double tol, double& angle) {
  const std::size_t n = a.size();
  const Vec2 ea = a[1 % n] - a[0];
  const Vec2 eb = b[(k + 1) % n] - b[k];
  angle = std::atan2(ea.y, ea.x) - std::atan2(eb.y, eb.x);
  for (std::size_t i = 0; i < n; ++i) {
    if (geom::norm(rotated(b[(k + i) % n], angle) - a[i]) > tol) return false;
  }
  return true;
}

}  // namespace

double ShapeType::period_rad() const { return 2.0 * std::numbers::pi / static_cast<double>(symmetry); }

geom::Pose2 ShapeType::member_pose(std::size_t m, const geom::Pose2& X_WT) const {
  return geom::compose(X_WT, type_from_member[m]);
}

bool match_footprints(const geom::ConvexPolygon& a, const geom::ConvexPolygon& b, geom::Pose2& X_AB, double tolerance_m) {
  if (a.size() != b.size()) return false;
  const Vec2 ca = a.centroid();
  const Vec2 cb = b.centroid();
  const std::vector<Vec2> ra = centred(a, ca);
  const std::vector<Vec2> rb = centred(b, cb);
  for (std::size_t k = 0; k < rb.size(); ++k) {
    double angle = 0.0;
    if (!matches_with_shift(ra, rb, k, tolerance_m, angle)) continue;
    // p_A = R (p_B - cb) + ca
    const Vec2 t = ca - rotated(cb, angle);
    X_AB = {t.x, t.y, angle};
    return true;
  }
  return false;
}

std::vector<ShapeType> shape_types(std::span<const model::ObjectShape> shapes) {
  std::vector<ShapeType> types;
  for (const model::ObjectShape& s : shapes) {
    bool placed = false;
    for (ShapeType& t : types) {
      if (!(t.color == s.color) || std::abs(t.height_m - s.height_m) > kShapeMatchTolerance) continue;
      geom::Pose2 X_TS;
      if (!match_footprints(t.footprint, s.footprint, X_TS)) continue;
      t.members.push_back(s);
      t.type_from_member.push_back(X_TS);
      placed = true;
      break;
    }
    if (placed) continue;
    ShapeType t{.members = {s},
                .type_from_member = {},
                .footprint = s.footprint,
                .height_m = s.height_m,
                .color = s.color};
    const Vec2 c = s.footprint.centroid();
    t.footprint = s.footprint.transformed({-c.x, -c.y, 0.0});
    t.type_from_member.push_back({-c.x, -c.y, 0.0});
    const std::vector<Vec2> ring(t.footprint.vertices().begin(), t.footprint.vertices().end());
    int symmetric = 0;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      double angle = 0.0;
      if (matches_with_shift(ring, ring, k, kShapeMatchTolerance, angle)) ++symmetric;
    }
    t.symmetry = std::max(1, symmetric);
    for (const Vec2 v : ring) t.radius_m = std::max(t.radius_m, geom::norm(v));
    types.push_back(std::move(t));
  }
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
