#include "synthetic_frames.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mog/model/pose_noise.hpp"
#include "mog/model/rng.hpp"

namespace mog::perception::testing {

namespace {

using model::Vec3;

struct Face {
  Vec3 n;      // outward normal
  double c;    // n . p <= c inside
};

struct Prism {
  std::vector<Face> faces;
  double min_x, max_x, min_y, max_y, height;
  model::Rgb color;
};

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  Vec3 normal{0.0, 0.0, 1.0};
  model::Rgb color;
  bool object = false;
};

double dot3(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

std::vector<Prism> prisms_of(const model::Scene& scene) {
  std::vector<Prism> out;
  for (const model::SceneObject& o : scene.objects()) {
    Prism p{.faces = {}, .min_x = 1e9, .max_x = -1e9, .min_y = 1e9, .max_y = -1e9,
            .height = o.shape().height_m, .color = o.shape().color};
    const auto v = o.footprint().vertices();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const geom::Vec2 a = v[i];
      const geom::Vec2 b = v[(i + 1) % v.size()];
      const geom::Vec2 e = b - a;
      const double len = geom::norm(e);
      const Vec3 n{e.y / len, -e.x / len, 0.0};
      p.faces.push_back({n, n.x * a.x + n.y * a.y});
      p.min_x = std::min(p.min_x, a.x);
      p.max_x = std::max(p.max_x, a.x);
      p.min_y = std::min(p.min_y, a.y);
      p.max_y = std::max(p.max_y, a.y);
    }
    p.faces.push_back({{0.0, 0.0, 1.0}, p.height});
    p.faces.push_back({{0.0, 0.0, -1.0}, 0.0});
    out.push_back(std::move(p));
  }
  return out;
}

// Cyrus-Beck clipping of the ray o + t d against a convex polyhedron: the entry t > eps.
bool intersect(const Prism& p, const Vec3& o, const Vec3& d, double eps, double& t_hit, Vec3& n_hit) {
  // quick reject: the ray's xy over the prism's height span
  if (d.z != 0.0) {
    const double t0 = (p.height - o.z) / d.z;
    const double t1 = (0.0 - o.z) / d.z;
    const double xa = o.x + t0 * d.x, xb = o.x + t1 * d.x;
    const double ya = o.y + t0 * d.y, yb = o.y + t1 * d.y;
    if (std::max(xa, xb) < p.min_x || std::min(xa, xb) > p.max_x || std::max(ya, yb) < p.min_y ||
        std::min(ya, yb) > p.max_y) {
      return false;
    }
  }
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = std::numeric_limits<double>::infinity();
  Vec3 n_in{};
  for (const Face& f : p.faces) {
    const double den = dot3(f.n, d);
    const double num = f.c - dot3(f.n, o);
    if (den == 0.0) {
      if (num < 0.0) return false;
      continue;
    }
    const double t = num / den;
    if (den < 0.0) {
      if (t > t_in) {
        t_in = t;
        n_in = f.n;
      }
    } else {
      t_out = std::min(t_out, t);
    }
    if (t_in > t_out) return false;
  }
  if (t_in > t_out || t_in <= eps) return false;
  t_hit = t_in;
  n_hit = n_in;
  return true;
}

struct Caster {
  const std::vector<Prism>& prisms;
  const SyntheticOptions& opt;

  Hit cast(const Vec3& o, const Vec3& d) const {
    Hit h;
    for (const Prism& p : prisms) {
      double t = 0.0;
      Vec3 n;
      if (intersect(p, o, d, 1e-9, t, n) && t < h.t) {
        h = {t, n, p.color, true};
      }
    }
    if (d.z < 0.0) {
      const double t = -o.z / d.z;
      const double x = o.x + t * d.x;
      const double y = o.y + t * d.y;
      if (std::abs(x) <= 0.5 * opt.table_size_x_m && std::abs(y) <= 0.5 * opt.table_size_y_m) {
        if (t < h.t) h = {t, {0.0, 0.0, 1.0}, opt.table_color, false};
      } else {
        const double tf = (-opt.floor_below_m - o.z) / d.z;
        if (tf < h.t) h = {tf, {0.0, 0.0, 1.0}, opt.floor_color, false};
      }
    }
    return h;
  }

  // true when the segment from p to q crosses a prism
  bool blocked(const Vec3& p, const Vec3& q) const {
    const Vec3 d{q.x - p.x, q.y - p.y, q.z - p.z};
    for (const Prism& pr : prisms) {
      double t = 0.0;
      Vec3 n;
      if (intersect(pr, p, d, 1e-7, t, n) && t < 1.0) return true;
    }
    return false;
  }
};

std::array<double, 3> shade(const Hit& h, const Vec3& light, const SyntheticOptions& o) {
  const double lambert = std::max(0.0, dot3(h.normal, light));
  const double f = o.ambient + o.diffuse * lambert;
  return {f * h.color.r, f * h.color.g, f * h.color.b};
}

}  // namespace

model::RgbdFrame render_synthetic(const model::Scene& scene, const model::CameraModel& camera,
                                  const SyntheticOptions& options) {
  const std::vector<Prism> prisms = prisms_of(scene);
  const Caster caster{prisms, options};
  const model::Transform3& X = camera.table_from_camera;
  const Vec3 origin = model::transform_point(X, {0.0, 0.0, 0.0});
  Vec3 light = options.light_direction;
  const double ll = std::sqrt(dot3(light, light));
  light = {light.x / ll, light.y / ll, light.z / ll};

  model::RgbdFrame f;
  f.camera = camera;
  const int w = camera.width;
  const int hgt = camera.height;
  f.color.assign(static_cast<std::size_t>(w * hgt * 3), 0);
  f.depth.assign(static_cast<std::size_t>(w * hgt), 0);
  std::vector<double> z(static_cast<std::size_t>(w * hgt), 0.0);
  std::vector<Vec3> points(z.size());

  model::Rng rng(options.seed);
  const Vec3 projector = model::transform_point(X, {options.projector_baseline_m, 0.0, 0.0});
  for (int v = 0; v < hgt; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v * w + u);
      const Vec3 dc = model::back_project(camera, u, v, 1.0);
      const Vec3 d = model::rotate_vector(X, dc);
      const Hit h = caster.cast(origin, d);
      z[i] = h.t;  // camera z of the point: d has unit camera z
      points[i] = {origin.x + h.t * d.x, origin.y + h.t * d.y, origin.z + h.t * d.z};
      std::array<double, 3> c{0.0, 0.0, 0.0};
      if (options.antialias) {
        for (const double du : {-0.25, 0.25}) {
          for (const double dv : {-0.25, 0.25}) {
            const Vec3 ds = model::rotate_vector(X, model::back_project(camera, u + du, v + dv, 1.0));
            const auto s = shade(caster.cast(origin, ds), light, options);
            for (int k = 0; k < 3; ++k) c[static_cast<std::size_t>(k)] += 0.25 * s[static_cast<std::size_t>(k)];
          }
        }
      } else {
        c = shade(h, light, options);
      }
      for (std::size_t k = 0; k < 3; ++k) {
        double val = c[k];
        if (options.noise) val += options.color_sigma * model::standard_normal(rng);
        f.color[3 * i + k] = static_cast<std::uint8_t>(std::clamp(std::lround(val), 0L, 255L));
      }
    }
  }
  for (std::size_t i = 0; i < z.size(); ++i) {
    double zi = z[i];
    if (options.noise) zi += options.depth_sigma_per_m2 * zi * zi * model::standard_normal(rng);
    const long q = std::lround(zi / camera.depth_scale);
    f.depth[i] = static_cast<std::uint16_t>(std::clamp(q, 0L, 65535L));
  }
  if (!options.noise) return f;

  // dropouts at depth edges, the projector's shadow, random holes
  for (int v = 0; v < hgt; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v * w + u);
      bool edge = false;
      for (const auto& [du, dv] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const int uu = u + du;
        const int vv = v + dv;
        if (uu < 0 || vv < 0 || uu >= w || vv >= hgt) continue;
        if (std::abs(z[static_cast<std::size_t>(vv * w + uu)] - z[i]) > 0.01) edge = true;
      }
      const double r = rng.uniform();
      if (edge && r < options.edge_dropout) f.depth[i] = 0;
      if (rng.uniform() < options.hole_share) f.depth[i] = 0;
      if (options.projector_baseline_m > 0.0 && caster.blocked(points[i], projector)) f.depth[i] = 0;
    }
  }
  return f;
}

}  // namespace mog::perception::testing
