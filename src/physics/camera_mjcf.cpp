#include "camera_mjcf.hpp"

#include <algorithm>
#include <cmath>

#include "strprintf.hpp"

namespace mog::physics::detail {

namespace {

// the key light's shadow map: its half-width (m) and resolution (texels a side), 1 mm a
// texel, finer than a camera pixel on the table (1.5 mm at 0.85 m).
constexpr double kShadowHalfWidth = 1.0;
constexpr int kShadowMapSize = 2048;

std::string rgba(model::Rgb c) { return strprintf("%.6g %.6g %.6g 1", c.r / 255.0, c.g / 255.0, c.b / 255.0); }

model::Vec3 unit(model::Vec3 v) {
  const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x / n, v.y / n, v.z / n};
}

// a closed prism mesh of the footprint, z in [0, h]: every face with its own vertices and
// normals, so MuJoCo's renderer shades its faces flat.
std::string prism_mesh(const std::string& name, const model::ObjectShape& s) {
  const auto v = s.footprint.vertices();
  const std::size_t n = v.size();
  const double h = s.height_m;
  std::string vert;
  std::string normal;
  std::string face;
  const auto add_vertex = [&](geom::Vec2 p, double z, double nx, double ny, double nz) {
    vert += strprintf("%.9g %.9g %.9g  ", p.x, p.y, z);
    normal += strprintf("%.6g %.6g %.6g  ", nx, ny, nz);
  };
  for (std::size_t i = 0; i < n; ++i) add_vertex(v[i], h, 0, 0, 1);   // top: 0 .. n-1
  for (std::size_t i = 0; i < n; ++i) add_vertex(v[i], 0, 0, 0, -1);  // bottom: n .. 2n-1
  for (std::size_t i = 1; i + 1 < n; ++i) {
    face += strprintf("%zu %zu %zu  ", std::size_t{0}, i, i + 1);
    face += strprintf("%zu %zu %zu  ", n, n + i + 1, n + i);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const geom::Vec2 a = v[i];
    const geom::Vec2 b = v[(i + 1) % n];
    const geom::Vec2 e = b - a;
    const double len = geom::norm(e);
    // outward: the interior of a counter-clockwise footprint is on the left of each edge.
    const double nx = e.y / len;
    const double ny = -e.x / len;
    const std::size_t base = 2 * n + 4 * i;
    add_vertex(a, 0, nx, ny, 0);
    add_vertex(b, 0, nx, ny, 0);
    add_vertex(b, h, nx, ny, 0);
    add_vertex(a, h, nx, ny, 0);
    face += strprintf("%zu %zu %zu  %zu %zu %zu  ", base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return "    <mesh name=\"" + name + "\" vertex=\"" + vert + "\" normal=\"" + normal + "\" face=\"" + face + "\"/>\n";
}

std::string box(const char* name, double x, double y, double z, double hx, double hy, double hz, model::Rgb c) {
  return strprintf("    <geom name=\"%s\" type=\"box\" pos=\"%.9g %.9g %.9g\" size=\"%.9g %.9g %.9g\" rgba=\"%s\"/>\n", name, x, y, z,
                   hx, hy, hz, rgba(c).c_str());
}

}  // namespace

std::string camera_object_body(std::size_t k) { return "object" + std::to_string(k); }

model::Vec3 key_light_position(const CameraRenderOptions& o) {
  const Rect& t = o.layout.table;
  const Rect& b = o.layout.bin;
  const double x0 = std::min(t.center.x - 0.5 * t.size_x_m, b.center.x - 0.5 * b.size_x_m);
  const double x1 = std::max(t.center.x + 0.5 * t.size_x_m, b.center.x + 0.5 * b.size_x_m);
  const double y0 = std::min(t.center.y - 0.5 * t.size_y_m, b.center.y - 0.5 * b.size_y_m);
  const double y1 = std::max(t.center.y + 0.5 * t.size_y_m, b.center.y + 0.5 * b.size_y_m);
  const model::Vec3 d = unit(o.lighting.key_direction);
  return {0.5 * (x0 + x1) - 2.0 * d.x, 0.5 * (y0 + y1) - 2.0 * d.y, -2.0 * d.z};
}

std::string build_camera_mjcf(std::span<const model::ObjectShape> objects, const CameraRenderOptions& o) {
  const Lighting& l = o.lighting;
  std::string x;
  x += "<mujoco model=\"mog_camera\">\n";
  x += "  <compiler angle=\"radian\"/>\n";
  // the statistic's extent scales the shadow map's clip box.
  x += strprintf("  <statistic extent=\"%g\" center=\"0 0 0\"/>\n", kShadowHalfWidth);
  x += "  <visual>\n";
  x += strprintf("    <quality shadowsize=\"%d\" offsamples=\"0\"/>\n", kShadowMapSize);
  x += "    <map shadowclip=\"1\"/>\n";
  x += "    <headlight active=\"0\" ambient=\"0 0 0\" diffuse=\"0 0 0\" specular=\"0 0 0\"/>\n";
  x += "  </visual>\n";
  x += "  <default>\n    <geom contype=\"0\" conaffinity=\"0\"/>\n  </default>\n";
  x += "  <asset>\n";
  for (std::size_t k = 0; k < objects.size(); ++k) x += prism_mesh(camera_object_body(k), objects[k]);
  x += "  </asset>\n";
  x += "  <worldbody>\n";
  const model::Vec3 d = unit(l.key_direction);
  const model::Vec3 p = key_light_position(o);
  x += strprintf("    <light name=\"key\" directional=\"true\" castshadow=\"%s\" pos=\"%.9g %.9g %.9g\" dir=\"%.9g %.9g %.9g\" "
                 "ambient=\"0 0 0\" diffuse=\"%.6g %.6g %.6g\" specular=\"%.6g %.6g %.6g\"/>\n",
                 l.shadows ? "true" : "false", p.x, p.y, p.z, d.x, d.y, d.z, l.key_intensity, l.key_intensity, l.key_intensity,
                 l.specular, l.specular, l.specular);
  // ambient light that reaches into the key light's shadows.
  x += strprintf("    <light name=\"ambient\" directional=\"true\" castshadow=\"false\" pos=\"0 0 3\" dir=\"0 0 -1\" "
                 "ambient=\"%.6g %.6g %.6g\" diffuse=\"0 0 0\" specular=\"0 0 0\"/>\n",
                 l.ambient, l.ambient, l.ambient);
  x += strprintf("    <geom name=\"floor\" type=\"plane\" pos=\"0 0 %.9g\" size=\"20 20 0.1\" rgba=\"%s\"/>\n", -o.table_height_m,
                 rgba(o.floor_color).c_str());
  const Rect& t = o.layout.table;
  constexpr double kTop = 0.02;  // the table top's thickness (m)
  x += box("table", t.center.x, t.center.y, -0.5 * kTop, 0.5 * t.size_x_m, 0.5 * t.size_y_m, 0.5 * kTop, o.table_color);
  // the bin: a floor and four walls 5 mm thick, its rim level with the table top.
  const Rect& b = o.layout.bin;
  constexpr double kWall = 0.005;
  const double depth = o.bin_depth_m;
  x += box("bin_floor", b.center.x, b.center.y, -depth - 0.5 * kWall, 0.5 * b.size_x_m, 0.5 * b.size_y_m, 0.5 * kWall, o.bin_color);
  x += box("bin_wall_x0", b.center.x - 0.5 * b.size_x_m + 0.5 * kWall, b.center.y, -0.5 * depth, 0.5 * kWall, 0.5 * b.size_y_m,
           0.5 * depth, o.bin_color);
  x += box("bin_wall_x1", b.center.x + 0.5 * b.size_x_m - 0.5 * kWall, b.center.y, -0.5 * depth, 0.5 * kWall, 0.5 * b.size_y_m,
           0.5 * depth, o.bin_color);
  x += box("bin_wall_y0", b.center.x, b.center.y - 0.5 * b.size_y_m + 0.5 * kWall, -0.5 * depth, 0.5 * b.size_x_m, 0.5 * kWall,
           0.5 * depth, o.bin_color);
  x += box("bin_wall_y1", b.center.x, b.center.y + 0.5 * b.size_y_m - 0.5 * kWall, -0.5 * depth, 0.5 * b.size_x_m, 0.5 * kWall,
           0.5 * depth, o.bin_color);
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const std::string name = camera_object_body(k);
    x += "    <body name=\"" + name + "\">\n";
    x += "      <geom type=\"mesh\" mesh=\"" + name + "\" rgba=\"" + rgba(objects[k].color) + "\"/>\n";
    x += "    </body>\n";
  }
  x += "  </worldbody>\n</mujoco>\n";
  return x;
}

}  // namespace mog::physics::detail
