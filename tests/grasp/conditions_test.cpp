#include "mog/grasp/conditions.hpp"

#include <limits>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "mog/geom/antipodal.hpp"
#include "test_support.hpp"

namespace mog::grasp {
namespace {

constexpr double kPi = std::numbers::pi;

model::ObjectShape shape_of(geom::ConvexPolygon p) {
  return {.name = {}, .object_class = {}, .footprint = std::move(p), .height_m = 0.03};
}

model::SceneObject box(const std::string& id, double sx, double sy, geom::Pose2 pose) {
  return {id, shape_of(geom::ConvexPolygon::rectangle(sx, sy)), pose};
}

std::vector<std::size_t> all(const model::Scene& s) {
  std::vector<std::size_t> g(s.size());
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = i;
  return g;
}

TEST(Conditions, SmallSquareCentredBetweenTheJaws) {
  const model::Scene s = model::Scene::make({box("sq", 0.015, 0.015, {0.2, 0.1, 0.0})});
  const GraspEvaluator ev(s, all(s));
  std::vector<double> areas(1);
  const ConditionResult r = ev.evaluate({0.2, 0.1, 0.0}, areas);
  EXPECT_FALSE(r.collision);
  EXPECT_NEAR(areas[0], 0.015 * 0.015, 1e-15);
  EXPECT_NEAR(r.total_area, 0.015 * 0.015, 1e-15);
  EXPECT_NEAR(r.h0, 0.015, 1e-15);
  EXPECT_NEAR(ev.h_fmin(), 0.015, 1e-15);
  EXPECT_TRUE(r.area_ok);
  EXPECT_TRUE(r.diameter_ok);
  EXPECT_EQ(r.reason, Reason::admissible);
}

TEST(Conditions, SquareWiderThanSAcrossTheAxis) {
  // a 30 mm square: S is 20 mm across, so A = 20 x 30 mm; its extent along the axis is 30 mm.
  const model::Scene s = model::Scene::make({box("sq", 0.03, 0.03, {0, 0, 0})});
  const GraspEvaluator ev(s, all(s));
  std::vector<double> areas(1);
  const ConditionResult r = ev.evaluate({0, 0, 0}, areas);
  EXPECT_NEAR(areas[0], 0.03 * 0.02, 1e-15);
  EXPECT_NEAR(r.h0, 0.03, 1e-15);
  EXPECT_EQ(r.reason, Reason::admissible);
  // the same along the other axis.
  EXPECT_NEAR(ev.evaluate({0, 0, kPi / 2}).h0, 0.03, 1e-15);
}

TEST(Conditions, TwoBoxesInARowWithAGap) {
  // 12 mm and 10 mm wide boxes along x with a 9 mm gap: h0 = 12 + 9 + 10 mm.
  const model::Scene s = model::Scene::make(
      {box("a", 0.012, 0.03, {-0.0105, 0.0, 0.0}), box("b", 0.010, 0.03, {0.0095, 0.0, 0.0})});
  // a spans [-0.0165, -0.0045]; b spans [0.0045, 0.0145].
  const GraspEvaluator ev(s, all(s));
  const ConditionResult r = ev.evaluate({0, 0, 0});
  EXPECT_NEAR(r.h0, 0.0145 + 0.0165, 1e-15);
  EXPECT_NEAR(r.b_left, 0.0375 - 0.0145, 1e-15);   // left jaw on the +x side
  EXPECT_NEAR(r.b_right, 0.0375 - 0.0165, 1e-15);
  EXPECT_NEAR(ev.h_fmin(), 0.022, 1e-15);
  EXPECT_EQ(r.reason, Reason::admissible);
  // with theta = pi the jaws swap sides; nothing else changes.
  EXPECT_NEAR(ev.evaluate({0, 0, kPi}).h0, 0.031, 1e-15);
}

TEST(Conditions, ObjectOutsideSFailsTheAreaCondition) {
  const model::Scene s =
      model::Scene::make({box("in", 0.015, 0.015, {0, 0, 0}), box("out", 0.015, 0.015, {0.0, 0.03, 0.0})});
  const GraspEvaluator ev(s, all(s));
  std::vector<double> areas(2);
  const ConditionResult r = ev.evaluate({0, 0, 0}, areas);
  EXPECT_GT(areas[0], 0.0);
  EXPECT_EQ(areas[1], 0.0);
  EXPECT_FALSE(r.area_ok);
  EXPECT_EQ(r.reason, Reason::area);
  // grasping only the first is fine.
  EXPECT_EQ(GraspEvaluator(s, {0}).evaluate({0, 0, 0}).reason, Reason::admissible);
}

TEST(Conditions, ObjectTouchingSOnlyHasNoArea) {
  // the square's edge lies on S's side at t = 0.01.
  const model::Scene s = model::Scene::make({box("t", 0.015, 0.015, {0.0, 0.0175, 0.0})});
  const GraspEvaluator ev(s, all(s));
  EXPECT_EQ(ev.evaluate({0, 0, 0}).reason, Reason::area);
}

TEST(Conditions, JawOverAnObjectIsACollisionEvenOutsideTheGroup) {
  const model::Scene s =
      model::Scene::make({box("in", 0.015, 0.015, {0, 0, 0}), box("under_jaw", 0.008, 0.008, {0.041, 0.0, 0.0})});
  const GraspEvaluator ev(s, {0});
  const ConditionResult r = ev.evaluate({0, 0, 0});
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.reason, Reason::collision);
  EXPECT_EQ(ev.colliding_objects({0, 0, 0}), std::vector<std::size_t>{1});
  // rotated by 90 degrees the jaws are clear of it.
  EXPECT_FALSE(ev.evaluate({0, 0, kPi / 2}).collision);
  // grazing contact is not a collision: the jaw's inner face at x = 0.0375 touches a box
  // whose right edge is there.
  const model::Scene g = model::Scene::make({box("touch", 0.0075, 0.01, {0.03375, 0.0, 0.0})});
  EXPECT_FALSE(GraspEvaluator(g, {0}).evaluate({0, 0, 0}).collision);
}

TEST(Conditions, TooWideGroup) {
  // two 40 mm wide squares: h_fmin = 80 mm > 75 mm opening.
  const model::Scene s =
      model::Scene::make({box("a", 0.04, 0.04, {-0.021, 0, 0}), box("b", 0.04, 0.04, {0.021, 0, 0})});
  const GraspEvaluator ev(s, all(s));
  EXPECT_TRUE(ev.too_wide());
  EXPECT_NEAR(ev.h_fmin(), 0.08, 1e-15);
  EXPECT_EQ(ev.evaluate({0, 0, kPi / 2}).reason, Reason::too_wide);
  EXPECT_EQ(ev.evaluate({0, 0, 0}).reason, Reason::collision);  // the jaws land on them
}

TEST(Conditions, CornerDippingIntoSFailsTheDiameterCondition) {
  // a 30 mm square turned 45 degrees, its centre 25 mm across the axis: only its corner
  // reaches S, an intersection 12.4 mm long along the axis, below its 30 mm width.
  const model::Scene s = model::Scene::make({box("d", 0.03, 0.03, {0.0, 0.025, kPi / 4})});
  const GraspEvaluator ev(s, all(s));
  const ConditionResult r = ev.evaluate({0, 0, 0});
  EXPECT_FALSE(r.collision);
  EXPECT_TRUE(r.area_ok);
  EXPECT_NEAR(r.h0, 2 * (0.01 - (0.025 - 0.015 * std::sqrt(2.0))), 1e-12);
  EXPECT_LT(r.h0, ev.h_fmin());
  EXPECT_EQ(r.reason, Reason::diameter);
}

TEST(Conditions, PaperObjectsLinedUp) {
  // three 36 x 12 mm rectangles with their short sides along x and 4 mm gaps.
  const geom::ConvexPolygon r = geom::ConvexPolygon::rectangle(0.036, 0.012);
  std::vector<model::SceneObject> objs;
  for (int i = 0; i < 3; ++i) objs.emplace_back("r" + std::to_string(i), shape_of(r), geom::Pose2{0.016 * (i - 1), 0.0, kPi / 2});
  const model::Scene s = model::Scene::make(std::move(objs));
  const GraspEvaluator ev(s, all(s));
  const ConditionResult res = ev.evaluate({0, 0, 0});
  EXPECT_NEAR(ev.h_fmin(), 0.036, 1e-15);
  EXPECT_NEAR(res.h0, 0.044, 1e-15);  // 3 x 12 mm + 2 x 4 mm
  EXPECT_NEAR(res.total_area, 3 * 0.012 * 0.020, 1e-15);
  EXPECT_EQ(res.reason, Reason::admissible);
}

// up to `count` random convex objects of about 15 mm, apart, within 5 cm of the origin
// (40 draws at most); each of at least 1e-5 m^2 and a minimum final diameter of `min_diameter`.
model::Scene random_scene(std::mt19937_64& rng, std::size_t count, double min_diameter) {
  std::uniform_real_distribution<double> pos(-0.05, 0.05);
  std::vector<model::SceneObject> objs;
  for (int k = 0; k < 40 && objs.size() < count; ++k) {
    geom::ConvexPolygon p = test::random_convex(rng, {pos(rng), pos(rng)}, 0.015);
    if (p.area() < 1e-5 || geom::min_final_diameter(p) < min_diameter) continue;
    bool free = true;
    for (const auto& o : objs) free = free && !geom::overlaps(o.footprint().vertices(), p.vertices(), 1e-6);
    if (free) objs.emplace_back("o" + std::to_string(objs.size()), shape_of(std::move(p)), geom::Pose2{});
  }
  return model::Scene::make(std::move(objs));
}

// randomised: the same conditions by an independent route, Boost.Geometry clipping and
// distances in the world frame, literally as eq. 4 and eq. 10 state them.
TEST(ConditionsOracle, AgreesWithBoostGeometry) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> pos(-0.05, 0.05);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  int admissible = 0, collisions = 0, area_fail = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const model::Scene s = random_scene(rng, 5, 0.002);
    const GraspEvaluator whole(s, all(s));
    const GraspEvaluator first(s, {0});
    const geom::Vec2 c0 = s.object(0).footprint().centroid();
    for (int q = 0; q < 50; ++q) {
      const GraspEvaluator& ev = q % 2 == 0 ? whole : first;
      // half of the grasps aim at the first object, so many are admissible for it.
      const Grasp g = q % 4 < 2 ? Grasp{0.5 * pos(rng), 0.5 * pos(rng), ang(rng)}
                                : Grasp{c0.x + 0.1 * pos(rng), c0.y + 0.1 * pos(rng), ang(rng)};
      const GraspGeometry geo = grasp_geometry(g, s.gripper());
      std::vector<double> areas(ev.group().size());
      const ConditionResult r = ev.evaluate(g, areas);
      bool near_boundary = false;
      bool boost_collision = false;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const auto obj = test::to_boost(s.object(i).footprint().vertices());
        for (const Quad* jaw : {&geo.left_jaw, &geo.right_jaw}) {
          // grazing overlaps below the collision tolerance are no collision by design.
          const double depth = geom::penetration_depth(ring(*jaw), s.object(i).footprint().vertices());
          near_boundary = near_boundary || (depth > -1e-9 && depth < kCollisionTolerance + 1e-9);
          test::BMulti hit;
          test::bg::intersection(test::to_boost(ring(*jaw)), obj, hit);
          boost_collision = boost_collision || test::bg::area(hit) > 0.0;
        }
      }
      double bl = std::numeric_limits<double>::infinity(), br = std::numeric_limits<double>::infinity();
      bool all_reach = true;
      for (std::size_t k = 0; k < ev.group().size(); ++k) {
        const auto obj = test::to_boost(s.object(ev.group()[k]).footprint().vertices());
        test::BMulti o_i;
        test::bg::intersection(test::to_boost(ring(geo.region)), obj, o_i);
        const double a = test::bg::area(o_i);
        ASSERT_NEAR(areas[k], a > kAreaTolerance ? a : 0.0, 1e-12) << trial;
        if (a > kAreaTolerance) {
          bl = std::min(bl, test::bg::distance(test::to_boost(ring(geo.left_jaw)), o_i));
          br = std::min(br, test::bg::distance(test::to_boost(ring(geo.right_jaw)), o_i));
        } else {
          all_reach = false;
        }
      }
      if (near_boundary) continue;
      ASSERT_EQ(r.collision, boost_collision) << trial << "," << q;
      ASSERT_EQ(r.area_ok, all_reach);
      const double h0 = std::isfinite(bl) ? s.gripper().opening_m - (bl + br) : 0.0;
      ASSERT_NEAR(r.h0, h0, 1e-12) << trial << "," << q;
      if (std::isfinite(bl)) {
        ASSERT_NEAR(r.b_left, bl, 1e-12);
        ASSERT_NEAR(r.b_right, br, 1e-12);
      }
      double hf = 0;
      for (const std::size_t i : ev.group()) hf += geom::min_final_diameter(s.object(i).shape().footprint);
      ASSERT_EQ(r.diameter_ok, h0 >= hf);
      admissible += r.reason == Reason::admissible ? 1 : 0;
      collisions += r.collision ? 1 : 0;
      area_fail += r.reason == Reason::area ? 1 : 0;
    }
  }
  EXPECT_GT(admissible, 50);
  EXPECT_GT(collisions, 500);
  EXPECT_GT(area_fail, 500);
}

// The conditions computed step by step, each object on its own and every step in full:
// the vertices in the grasp frame; the SAT depth (the smallest overlap over the box axes
// and the polygon's edge normals, each over its length) of each jaw; the clip to S by
// its four sides in turn. The arithmetic is evaluate()'s, so the two agree bit for bit.
class ReferenceConditions {
 public:
  ReferenceConditions(const model::Scene& scene, std::vector<std::size_t> group) : scene_(scene), group_(std::move(group)) {
    for (const std::size_t i : group_) h_fmin_ += geom::min_final_diameter(scene.object(i).shape().footprint);
  }

  ConditionResult evaluate(const Grasp& g, std::vector<double>& areas) const {
    const model::Gripper& gr = scene_.gripper();
    const geom::Vec2 c{g.x, g.y};
    const geom::Vec2 axis = geom::unit_from_angle(g.theta);
    const double ho = 0.5 * gr.opening_m;
    const double hl = 0.5 * gr.plate_length_m;
    ConditionResult r;
    for (std::size_t i = 0; i < scene_.size(); ++i) {
      const Local o = local(i, c, axis);
      const bool near = !(std::abs(o.t) >= hl + o.radius || std::abs(o.s) >= ho + gr.plate_thickness_m + o.radius) &&
                        !(std::abs(o.s) + o.radius <= ho);
      r.collision = r.collision || (near && (depth(o.ring, {ho, ho + gr.plate_thickness_m, -hl, hl}) > kCollisionTolerance ||
                                             depth(o.ring, {-ho - gr.plate_thickness_m, -ho, -hl, hl}) > kCollisionTolerance));
    }
    double s_max = -kInf, s_min = kInf;
    bool all_reach = true;
    areas.assign(group_.size(), 0.0);
    for (std::size_t k = 0; k < group_.size(); ++k) {
      const Local o = local(group_[k], c, axis);
      if (!(std::abs(o.s) < ho + o.radius && std::abs(o.t) < hl + o.radius)) {
        all_reach = false;
        continue;
      }
      std::vector<geom::Vec2> part = o.ring;
      part = cut(part, [&](geom::Vec2 p) { return 1.0 * (p.x - ho); });
      part = cut(part, [&](geom::Vec2 p) { return -1.0 * (p.x - -ho); });
      part = cut(part, [&](geom::Vec2 p) { return 1.0 * (p.y - hl); });
      part = cut(part, [&](geom::Vec2 p) { return -1.0 * (p.y - -hl); });
      const double area = std::max(0.0, geom::signed_area(part));
      if (area > kAreaTolerance) {
        for (const geom::Vec2& p : part) {
          s_max = std::max(s_max, p.x);
          s_min = std::min(s_min, p.x);
        }
        areas[k] = area;
        r.total_area += area;
      } else {
        all_reach = false;
      }
    }
    r.h0 = s_max >= s_min ? s_max - s_min : 0.0;
    r.b_left = s_max >= s_min ? ho - s_max : gr.opening_m;
    r.b_right = s_max >= s_min ? s_min + ho : gr.opening_m;
    r.area_ok = all_reach;
    r.diameter_ok = r.h0 >= h_fmin_;
    r.reason = r.collision                ? Reason::collision
               : h_fmin_ > gr.opening_m   ? Reason::too_wide
               : !r.area_ok               ? Reason::area
               : !r.diameter_ok           ? Reason::diameter
                                          : Reason::admissible;
    return r;
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  struct Local {
    std::vector<geom::Vec2> ring;  // the footprint in the grasp frame
    double s, t, radius;           // its centroid there, and its reach from the centroid
  };
  struct Rect {
    double s0, s1, t0, t1;
  };

  Local local(std::size_t i, geom::Vec2 c, geom::Vec2 axis) const {
    const geom::ConvexPolygon& fp = scene_.object(i).footprint();
    Local o;
    const geom::Vec2 centre = fp.centroid() - c;
    o.s = geom::dot(centre, axis);
    o.t = geom::dot(centre, geom::perp(axis));
    o.radius = 0.0;
    for (const geom::Vec2& p : fp.vertices()) {
      o.radius = std::max(o.radius, geom::norm(p - fp.centroid()));
      o.ring.push_back({geom::dot(p - c, axis), geom::dot(p - c, geom::perp(axis))});
    }
    return o;
  }

  static double depth(const std::vector<geom::Vec2>& ring, const Rect& box) {
    double lo_s = kInf, hi_s = -kInf, lo_t = kInf, hi_t = -kInf;
    for (const geom::Vec2& p : ring) {
      lo_s = std::min(lo_s, p.x);
      hi_s = std::max(hi_s, p.x);
      lo_t = std::min(lo_t, p.y);
      hi_t = std::max(hi_t, p.y);
    }
    double d = std::min(std::min(hi_s, box.s1) - std::max(lo_s, box.s0), std::min(hi_t, box.t1) - std::max(lo_t, box.t0));
    const std::vector<geom::Vec2> corners{{box.s0, box.t0}, {box.s1, box.t0}, {box.s1, box.t1}, {box.s0, box.t1}};
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const geom::Vec2 e = ring[(i + 1) % ring.size()] - ring[i];
      const geom::Vec2 normal{e.y, -e.x};
      const auto extent = [&](const std::vector<geom::Vec2>& pts) {
        double lo = kInf, hi = -kInf;
        for (const geom::Vec2& p : pts) {
          lo = std::min(lo, geom::dot(p, normal));
          hi = std::max(hi, geom::dot(p, normal));
        }
        return std::pair{lo, hi};
      };
      const auto [plo, phi] = extent(ring);
      const auto [blo, bhi] = extent(corners);
      d = std::min(d, (std::min(phi, bhi) - std::max(plo, blo)) / geom::norm(normal));
    }
    return d;
  }

  // the ring's part where side(p) <= 0, side linear along the ring's edges.
  static std::vector<geom::Vec2> cut(const std::vector<geom::Vec2>& ring, const auto& side) {
    std::vector<geom::Vec2> out;
    if (ring.size() < 3) return out;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const geom::Vec2 p = ring[i];
      const geom::Vec2 q = ring[(i + 1) % ring.size()];
      const double dp = side(p);
      const double dq = side(q);
      if (dp <= 0.0) out.push_back(p);
      if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) out.push_back(p + (dp / (dp - dq)) * (q - p));
    }
    if (out.size() < 3) out.clear();
    return out;
  }

  const model::Scene& scene_;
  std::vector<std::size_t> group_;
  double h_fmin_ = 0.0;
};

// evaluate() against the reference, bit for bit, on random scenes and grasps: many of
// them near a jaw or S (grazing jaws, objects partly in S), for groups of all or some objects.
TEST(ConditionsOracle, BitIdenticalToTheReferenceSteps) {
  std::mt19937_64 rng(123);
  // a grasp within `spread` of `aim` along x and y, at any orientation.
  const auto grasp_near = [&rng](geom::Vec2 aim, double spread) {
    std::uniform_real_distribution<double> u(-spread, spread);
    return Grasp{aim.x + u(rng), aim.y + u(rng), std::uniform_real_distribution<double>(-kPi, kPi)(rng)};
  };
  int collisions = 0, admissible = 0, partial = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const model::Scene s = random_scene(rng, 6, 0.0);
    std::vector<std::size_t> some;
    for (std::size_t i = 0; i < s.size(); i += 2) some.push_back(i);
    const std::vector<std::size_t> groups[] = {all(s), some, {s.size() - 1}};
    for (const std::vector<std::size_t>& group : groups) {
      const GraspEvaluator ev(s, group);
      const ReferenceConditions ref(s, group);
      for (int q = 0; q < 60; ++q) {
        const geom::Vec2 aim = s.object(group[static_cast<std::size_t>(q) % group.size()]).footprint().centroid();
        const Grasp g = q % 3 == 0 ? grasp_near({0.0, 0.0}, 0.03) : grasp_near(aim, 0.015);
        std::vector<double> areas(group.size()), expected_areas;
        const ConditionResult r = ev.evaluate(g, areas);
        const ConditionResult e = ref.evaluate(g, expected_areas);
        ASSERT_EQ(r.collision, e.collision) << trial << "," << q;
        ASSERT_EQ(r.reason, e.reason) << trial << "," << q;
        // bit for bit: == on doubles, and no NaN in either.
        ASSERT_EQ(r.total_area, e.total_area) << trial << "," << q;
        ASSERT_EQ(r.h0, e.h0) << trial << "," << q;
        ASSERT_EQ(r.b_left, e.b_left) << trial << "," << q;
        ASSERT_EQ(r.b_right, e.b_right) << trial << "," << q;
        ASSERT_EQ(r.area_ok, e.area_ok);
        ASSERT_EQ(r.diameter_ok, e.diameter_ok);
        for (std::size_t k = 0; k < group.size(); ++k) {
          ASSERT_EQ(areas[k], expected_areas[k]) << trial << "," << q << "," << k;
          partial += areas[k] > 0.0 && areas[k] < s.object(group[k]).footprint().area() * 0.999 ? 1 : 0;
        }
        collisions += r.collision ? 1 : 0;
        admissible += r.reason == Reason::admissible ? 1 : 0;
      }
    }
  }
  EXPECT_GT(collisions, 5000);
  EXPECT_GT(admissible, 500);
  EXPECT_GT(partial, 5000);
}

// a jaw over an object by about the collision tolerance, from either side of it: the
// decision on squares near the tolerance, and the exact one where they are too close.
TEST(ConditionsOracle, GrazingJawsDecideAsTheReference) {
  const model::Gripper gr;
  const double ho = 0.5 * gr.opening_m;
  int collisions = 0, free = 0;
  for (int k = -40; k <= 40; ++k) {
    for (const double theta : {0.0, 0.3, kPi / 2, 2.0}) {
      // a 20 mm square whose right side is (1e-6 + k * 1e-9) m past the right jaw's outer face.
      const double overlap = kCollisionTolerance + k * 1e-9;
      const double x = -ho - gr.plate_thickness_m - 0.010 + overlap;
      const model::Scene s = model::Scene::make({box("a", 0.020, 0.020, geom::Pose2{x, 0.0, 0.0})});
      const GraspEvaluator ev(s, all(s));
      const ReferenceConditions ref(s, all(s));
      const geom::Vec2 axis = geom::unit_from_angle(theta);
      for (const double slide : {0.0, 1e-12, 3e-7}) {
        // the grasp frame turned by theta about the square's reach; only theta = 0 grazes.
        const Grasp g{slide * axis.x, slide * axis.y, theta};
        std::vector<double> areas(1), expected;
        const ConditionResult r = ev.evaluate(g, areas);
        ASSERT_EQ(r.collision, ref.evaluate(g, expected).collision) << k << "," << theta << "," << slide;
        (r.collision ? collisions : free) += 1;
      }
    }
  }
  EXPECT_GT(collisions, 10);
  EXPECT_GT(free, 10);
}

}  // namespace
}  // namespace mog::grasp
