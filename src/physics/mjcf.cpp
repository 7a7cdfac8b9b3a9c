#include "mjcf.hpp"

#include "strprintf.hpp"

#include "mog/grasp/grasp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

namespace mog::physics::detail {

namespace {

// contact stiffness: the stiffest the time step allows (time constant 2 dt), nearly
// hard impedance; penetration at 100 N stays at 0.01-0.05 mm.
constexpr double kSolImp0 = 0.99;
constexpr double kSolImp1 = 0.999;
constexpr double kSolImpWidth = 0.001;

// mean distance of the footprint's area from its centroid, ~ (2/3) sqrt(2 J / A) with J
// the polar second moment about the centroid (exact for a disc).
double mean_radius(const geom::ConvexPolygon& p) {
  const geom::Vec2 c = p.centroid();
  double j = 0.0;
  const auto v = p.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const geom::Vec2 a = v[i] - c;
    const geom::Vec2 b = v[(i + 1) % v.size()] - c;
    const double cr = geom::cross(a, b);
    j += cr * (a.x * a.x + a.x * b.x + b.x * b.x + a.y * a.y + a.y * b.y + b.y * b.y);
  }
  j /= 12.0;
  return (2.0 / 3.0) * std::sqrt(2.0 * j / p.area());
}

// MuJoCo 2.2's box-box collider misjudges depth (by millimetres, at once) between boxes
// whose top and bottom faces are exactly coplanar, as equal prisms on a table are. In
// the planar world, where nothing rests on the faces, each object's geometry is raised
// by a different 0-0.6 mm so no two are coplanar.
double z_stagger(const PhysicsOptions& o, std::size_t k) {
  return o.planar_objects ? 1e-4 * static_cast<double>(k % 7) : 0.0;
}

// the object's mass (kg): fixed, or from the density and the prism's volume.
double object_mass(const PhysicsOptions& o, const model::ObjectShape& s) {
  return o.object_mass_kg > 0.0 ? o.object_mass_kg : o.object_density_kg_m3 * s.footprint.area() * s.height_m;
}

// a hollow object: one box wall per footprint edge, kHollowWall thick, inside the
// footprint, as tall as the object; the walls share the object's mass by length.
std::string hollow_walls(const std::string& name, const model::ObjectShape& s, double dz, const PhysicsOptions& o,
                         const std::string& contact) {
  const auto v = s.footprint.vertices();
  double perimeter = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) perimeter += geom::norm(v[(i + 1) % v.size()] - v[i]);
  const double mass = object_mass(o, s);
  std::string x;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const geom::Vec2 a = v[i];
    const geom::Vec2 b = v[(i + 1) % v.size()];
    const double len = geom::norm(b - a);
    const geom::Vec2 along = (1.0 / len) * (b - a);
    const geom::Vec2 inward{-along.y, along.x};  // counter-clockwise footprint: the interior is to the left
    const geom::Vec2 mid = 0.5 * (a + b) + (0.5 * kHollowWall) * inward;
    x += strprintf("      <geom name=\"%s_w%zu\" type=\"box\" pos=\"%.12g %.12g %.12g\" euler=\"0 0 %.12g\" "
                   "size=\"%.12g %.12g %.12g\" mass=\"%.9g\" %s/>\n",
                   name.c_str(), i, mid.x, mid.y, dz + 0.5 * s.height_m, std::atan2(along.y, along.x), 0.5 * len,
                   0.5 * kHollowWall, 0.5 * s.height_m, mass * len / perimeter, contact.c_str());
  }
  return x;
}

}  // namespace

std::string object_body_name(std::size_t k) { return "obj" + std::to_string(k); }

double pose_number(double v) { return std::strtod(strprintf("%.12g", v).c_str(), nullptr); }

bool is_rectangle(const geom::ConvexPolygon& p) {
  if (p.size() != 4) return false;
  for (std::size_t i = 0; i < 4; ++i) {
    const geom::Vec2 a = p.vertex(i);
    const geom::Vec2 b = p.vertex((i + 1) % 4);
    const geom::Vec2 c = p.vertex((i + 2) % 4);
    const double d = geom::dot(b - a, c - b);
    if (std::abs(d) > 1e-6 * geom::norm(b - a) * geom::norm(c - b)) return false;
  }
  return true;
}

double jaw_bottom(const model::Scene& scene, std::span<const std::size_t> objects) {
  return grasp::plate_bottom_height(scene, objects);
}

std::string build_mjcf(const model::Scene& scene, std::span<const std::size_t> objects, const PhysicsOptions& options,
                       bool carry_joints) {
  return build_mjcf_text(scene, objects, options, carry_joints).text;
}

MjcfText build_mjcf_text(const model::Scene& scene, std::span<const std::size_t> objects, const PhysicsOptions& o,
                         bool carry_joints) {
  const model::Gripper& g = scene.gripper();
  const std::size_t n = objects.size();
  const double tc = 2.0 * o.timestep_s;
  // buffers: the most seen over the protocol's admissible grasps is 5n + 5 contacts and
  // 19n + 15 constraint rows for n objects; these leave a quarter more. MuJoCo clears
  // them every reset, its constraint matrices and its stack grow with their square, and
  // a fresh process pays for every page of them, so no larger. A full buffer is a MuJoCo
  // warning: an inconclusive verdict, never a wrong one.
  // a hollow object has a wall per edge, each a box that meets its neighbours' walls in
  // up to 8 points: four times the buffers (not measured beyond the sanity tests and the
  // solid-against-hollow comparison of docs/physics.md, where none filled).
  const std::size_t scale = o.hollow_objects ? 4 : 1;
  const std::size_t nconmax = (10 + 7 * n) * scale;
  const std::size_t njmax = (24 + 24 * n) * scale;
  std::string x;
  std::vector<std::pair<std::size_t, std::size_t>> pose_spans;  // of each body's pose in x
  x += "<mujoco model=\"mog_grasp\">\n";
  x += "  <compiler angle=\"radian\" inertiafromgeom=\"true\" exactmeshinertia=\"true\"/>\n";
  x += strprintf("  <option timestep=\"%.9g\" gravity=\"0 0 -9.81\" integrator=\"Euler\" solver=\"Newton\" iterations=\"50\" "
           "tolerance=\"1e-8\" cone=\"elliptic\" noslip_iterations=\"0\" impratio=\"1\">\n"
           "    <flag multiccd=\"enable\"/>\n  </option>\n",
           o.timestep_s);
  x += strprintf("  <size nconmax=\"%zu\" njmax=\"%zu\"/>\n", nconmax, njmax);
  x += "  <default>\n";
  x += strprintf("    <geom condim=\"3\" solref=\"%.9g 1\" solimp=\"%g %g %g\" margin=\"0\"/>\n", tc, kSolImp0, kSolImp1,
           kSolImpWidth);
  x += strprintf("    <joint solreflimit=\"%.9g 1\" solimplimit=\"%g %g %g\"/>\n", tc, kSolImp0, kSolImp1, kSolImpWidth);
  x += "  </default>\n  <asset>\n";
  for (std::size_t k = 0; k < n; ++k) {
    const model::ObjectShape& s = scene.object(objects[k]).shape();
    if (o.hollow_objects || is_rectangle(s.footprint)) continue;
    x += "    <mesh name=\"" + object_body_name(k) + "\" vertex=\"";
    const double dz = z_stagger(o, k);
    for (const double z : {dz, dz + s.height_m}) {
      for (const geom::Vec2& v : s.footprint.vertices()) x += strprintf("%.9g %.9g %.9g  ", v.x, v.y, z);
    }
    x += "\"/>\n";
  }
  x += "  </asset>\n  <worldbody>\n";
  // priorities: jaw (2) and table (1) contacts use the jaw's and the table's friction,
  // object-object contacts the objects' own.
  // a planar world's table is the objects' z limit: no contacts with it.
  x += strprintf("    <geom name=\"table\" type=\"plane\" size=\"5 5 0.1\" friction=\"%g 0.005 0.0001\" priority=\"1\"%s/>\n",
           o.table_friction, o.planar_objects ? " contype=\"0\" conaffinity=\"0\"" : "");
  const double half_open = 0.5 * g.opening_m;
  const double stroke = half_open - 0.5 * kMinGap;
  const double z0 = jaw_bottom(scene, objects);
  const double lift_mass = kGripperMass + 2 * o.jaw_mass_kg;
  x += strprintf("    <body name=\"%s\" mocap=\"true\">\n", kBaseBody);
  if (carry_joints) {
    const double carried = kCarrierMass + lift_mass;
    x += "      <body name=\"carrier\">\n";
    for (const auto& [joint, axis] : {std::pair{kCarryXJoint, "1 0 0"}, std::pair{kCarryYJoint, "0 1 0"}}) {
      x += strprintf("        <joint name=\"%s\" type=\"slide\" axis=\"%s\" damping=\"%.9g\"/>\n", joint, axis,
                     2.0 * std::sqrt(kCarryStiffness * carried));
    }
    x += strprintf("        <inertial pos=\"0 0 0.06\" mass=\"%g\" diaginertia=\"0.01 0.01 0.01\"/>\n", kCarrierMass);
  }
  x += "      <body name=\"gripper\">\n";
  x += strprintf("        <joint name=\"%s\" type=\"slide\" axis=\"0 0 1\" damping=\"%.9g\"/>\n", kLiftJoint,
           2.0 * std::sqrt(kLiftStiffness * lift_mass));
  x += strprintf("        <inertial pos=\"0 0 0.06\" mass=\"%g\" diaginertia=\"0.01 0.01 0.01\"/>\n", kGripperMass);
  // each jaw: a motor of the gripper force against joint damping force/speed, so it
  // closes at close_speed when free and pushes with exactly the force when stalled.
  for (const int side : {+1, -1}) {
    const char* joint = side > 0 ? kLeftJoint : kRightJoint;
    x += strprintf("        <body name=\"%s\" pos=\"%.9g 0 %.9g\">\n", joint, side * (half_open + 0.5 * g.plate_thickness_m),
             z0 + 0.5 * g.plate_height_m);
    x += strprintf("          <joint name=\"%s\" type=\"slide\" axis=\"%d 0 0\" limited=\"true\" range=\"0 %.9g\" "
             "damping=\"%.9g\"/>\n",
             joint, -side, stroke, o.damped_jaws ? g.force_n / o.close_speed_mps : 0.0);
    x += strprintf("          <geom type=\"box\" size=\"%.9g %.9g %.9g\" mass=\"%g\" friction=\"%g 0.005 0.0001\" "
             "priority=\"2\"/>\n",
             0.5 * g.plate_thickness_m, 0.5 * g.plate_length_m, 0.5 * g.plate_height_m, o.jaw_mass_kg, o.jaw_friction);
    x += "        </body>\n";
  }
  x += carry_joints ? "      </body>\n      </body>\n    </body>\n" : "      </body>\n    </body>\n";
  for (std::size_t k = 0; k < n; ++k) {
    const model::SceneObject& obj = scene.object(objects[k]);
    const model::ObjectShape& s = obj.shape();
    const std::string name = object_body_name(k);
    // body frame = object frame, on the table (pose_number reads these numbers back).
    x += "    <body name=\"" + name + "\"";
    const std::size_t pose_begin = x.size();
    x += strprintf(" pos=\"%.12g %.12g 0\" euler=\"0 0 %.12g\"", obj.pose().x, obj.pose().y, obj.pose().theta);
    pose_spans.emplace_back(pose_begin, x.size());
    x += ">\n";
    if (o.planar_objects) {
      // dry table friction: mu m g on each planar axis, mu m g r_mean against turning.
      const double weight = object_mass(o, s) * 9.81;
      const double force = o.table_friction * weight;
      const double torque = force * mean_radius(s.footprint);
      x += strprintf("      <joint type=\"slide\" axis=\"1 0 0\" frictionloss=\"%.9g\"/>\n", force);
      x += strprintf("      <joint type=\"slide\" axis=\"0 1 0\" frictionloss=\"%.9g\"/>\n", force);
      x += "      <joint type=\"slide\" axis=\"0 0 1\" limited=\"true\" range=\"0 1\"/>\n";
      x += strprintf("      <joint type=\"hinge\" axis=\"0 0 1\" frictionloss=\"%.9g\"/>\n", torque);
    } else {
      x += "      <freejoint/>\n";
    }
    // condim 1: exactly frictionless, and cheaper.
    const std::string contact =
        strprintf("friction=\"%.9g 0.005 0.0001\" condim=\"%d\"", o.object_friction, o.object_friction > 0.0 ? 3 : 1);
    const std::string common =
        o.object_mass_kg > 0.0 ? strprintf("mass=\"%.9g\" ", o.object_mass_kg) + contact
                               : strprintf("density=\"%.9g\" ", o.object_density_kg_m3) + contact;
    if (o.hollow_objects) {
      x += hollow_walls(name, s, z_stagger(o, k), o, contact);
    } else if (is_rectangle(s.footprint)) {
      const geom::Vec2 a = s.footprint.vertex(0);
      const geom::Vec2 b = s.footprint.vertex(1);
      const geom::Vec2 c = s.footprint.vertex(2);
      const geom::Vec2 mid = 0.5 * (a + c);
      x += strprintf("      <geom name=\"%s\" type=\"box\" pos=\"%.12g %.12g %.12g\" euler=\"0 0 %.12g\" size=\"%.12g %.12g "
               "%.12g\" %s/>\n",
               name.c_str(), mid.x, mid.y, z_stagger(o, k) + 0.5 * s.height_m, std::atan2(b.y - a.y, b.x - a.x),
               0.5 * geom::norm(b - a),
               0.5 * geom::norm(c - b), 0.5 * s.height_m, common.c_str());
    } else {
      x += strprintf("      <geom name=\"%s\" type=\"mesh\" mesh=\"%s\" %s/>\n", name.c_str(), name.c_str(), common.c_str());
    }
    x += "    </body>\n";
  }
  x += "  </worldbody>\n";
  // the stroke limits keep the jaws 1 mm apart: they never touch, so no collision test.
  x += strprintf("  <contact>\n    <exclude body1=\"%s\" body2=\"%s\"/>\n  </contact>\n", kLeftJoint, kRightJoint);
  x += "  <actuator>\n";
  x += strprintf("    <motor name=\"%s\" joint=\"%s\" gear=\"%.9g\" ctrllimited=\"true\" ctrlrange=\"0 1\"/>\n", kLeftMotor,
           kLeftJoint, g.force_n);
  x += strprintf("    <motor name=\"%s\" joint=\"%s\" gear=\"%.9g\" ctrllimited=\"true\" ctrlrange=\"0 1\"/>\n", kRightMotor,
           kRightJoint, g.force_n);
  x += strprintf("    <position name=\"%s\" joint=\"%s\" kp=\"%g\" ctrllimited=\"true\" ctrlrange=\"-1 1\"/>\n", kLiftServo,
           kLiftJoint, kLiftStiffness);
  if (carry_joints) {
    for (const auto& [servo, joint] : {std::pair{kCarryXServo, kCarryXJoint}, std::pair{kCarryYServo, kCarryYJoint}}) {
      x += strprintf("    <position name=\"%s\" joint=\"%s\" kp=\"%g\" ctrllimited=\"true\" ctrlrange=\"-5 5\"/>\n", servo,
                     joint, kCarryStiffness);
    }
  }
  x += "  </actuator>\n</mujoco>\n";
  MjcfText out;
  std::size_t from = 0;
  for (const auto& [begin, end] : pose_spans) {
    out.structure.append(x, from, begin - from);
    from = end;
  }
  out.structure.append(x, from);
  out.text = std::move(x);
  return out;
}

}  // namespace mog::physics::detail
