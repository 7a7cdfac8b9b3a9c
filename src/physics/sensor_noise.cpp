#include "sensor_noise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>


namespace mog::physics::detail {

namespace {

// standard normal draws, both of each Box-Muller pair used (model::standard_normal uses
// one): a noisy frame takes a million of them.
class NormalDraws {
 public:
  explicit NormalDraws(model::Rng& rng) : rng_(rng) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // 1 - u lies in (0, 1], so the log is finite.
    const double r = std::sqrt(-2.0 * std::log(1.0 - rng_.uniform()));
    const double a = 2.0 * std::numbers::pi * rng_.uniform();
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  model::Rng& rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

std::size_t index(const MetricImage& im, int u, int v) {
  return static_cast<std::size_t>(v) * static_cast<std::size_t>(im.width) + static_cast<std::size_t>(u);
}

}  // namespace

void drop_projector_shadows(MetricImage& im, const PinholeView& view, double baseline_m) {
  if (baseline_m == 0.0) return;
  const double fb = view.f * std::abs(baseline_m);
  std::vector<std::uint8_t> shadow(im.z_m.size(), 0);
  // a pixel u of depth z meets the projector's image at column u - f b / z (projector on
  // +x; + for -x). Scanning from the projector's side, a point is in shadow when a point
  // already passed, nearer the projector, reaches the projector at a column beyond its own.
  for (int v = 0; v < im.height; ++v) {
    double reach = std::numeric_limits<double>::infinity();
    for (int k = 0; k < im.width; ++k) {
      const int u = baseline_m > 0.0 ? im.width - 1 - k : k;
      const std::size_t i = index(im, u, v);
      const double z = im.z_m[i];
      if (z <= 0.0) continue;
      // in the scan's own direction: decreasing columns for +x, increasing (negated) for -x.
      const double p = baseline_m > 0.0 ? u - fb / z : -(u + fb / z);
      if (reach < p - 1e-9) shadow[i] = 1;
      reach = std::min(reach, p);
    }
  }
  for (std::size_t i = 0; i < shadow.size(); ++i) {
    if (shadow[i] != 0) im.z_m[i] = 0.0;
  }
}

void drop_edges(MetricImage& im, const DepthNoise& o, model::Rng& rng) {
  if (o.edge_dropout_probability <= 0.0) return;
  const int w = im.width;
  const int h = im.height;
  std::vector<std::uint8_t> edge(im.z_m.size(), 0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const double z = im.z_m[index(im, u, v)];
      if (z <= 0.0) continue;
      const auto step = [&](int du, int dv) {
        const int a = u + du;
        const int b = v + dv;
        if (a >= w || b >= h) return false;
        const double y = im.z_m[index(im, a, b)];
        return y > 0.0 && std::abs(y - z) > o.edge_jump_m;
      };
      if (step(1, 0)) edge[index(im, u, v)] = edge[index(im, u + 1, v)] = 1;
      if (step(0, 1)) edge[index(im, u, v)] = edge[index(im, u, v + 1)] = 1;
    }
  }
  // the band: within edge_band_px (Chebyshev distance) of an edge pixel, rows then columns.
  const int r = std::max(0, o.edge_band_px);
  std::vector<std::uint8_t> rows(edge.size(), 0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (edge[index(im, u, v)] == 0) continue;
      for (int a = std::max(0, u - r); a <= std::min(w - 1, u + r); ++a) rows[index(im, a, v)] = 1;
    }
  }
  std::vector<std::uint8_t> band(edge.size(), 0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (rows[index(im, u, v)] == 0) continue;
      for (int b = std::max(0, v - r); b <= std::min(h - 1, v + r); ++b) band[index(im, u, b)] = 1;
    }
  }
  for (std::size_t i = 0; i < band.size(); ++i) {
    if (band[i] != 0 && im.z_m[i] > 0.0 && rng.uniform() < o.edge_dropout_probability) im.z_m[i] = 0.0;
  }
}

void add_depth_noise(MetricImage& im, const DepthNoise& o, model::Rng& rng) {
  const int w = im.width;
  const int h = im.height;
  // holes: discs of missing depth, as specular or dark spots leave in a real frame.
  const auto most = static_cast<std::uint64_t>(std::llround(std::max(0.0, 2.0 * o.holes_per_frame)));
  const std::uint64_t holes = rng.below(most + 1);
  const int max_r = std::max(1, o.max_hole_radius_px);
  for (std::uint64_t k = 0; k < holes; ++k) {
    const int cu = static_cast<int>(rng.below(static_cast<std::uint64_t>(w)));
    const int cv = static_cast<int>(rng.below(static_cast<std::uint64_t>(h)));
    const int r = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(max_r)));
    for (int v = std::max(0, cv - r); v <= std::min(h - 1, cv + r); ++v) {
      for (int u = std::max(0, cu - r); u <= std::min(w - 1, cu + r); ++u) {
        if ((u - cu) * (u - cu) + (v - cv) * (v - cv) <= r * r) im.z_m[index(im, u, v)] = 0.0;
      }
    }
  }
  NormalDraws normal(rng);
  for (double& z : im.z_m) {
    if (z <= 0.0) continue;
    z += o.sigma_at_1m_m * z * z * normal.next();
    if (z < o.min_range_m || z > o.max_range_m) z = 0.0;
  }
}

void add_color_noise(MetricImage& im, const ColorNoise& o, model::Rng& rng) {
  if (o.sigma_levels <= 0.0) return;
  NormalDraws normal(rng);
  for (std::uint8_t& c : im.rgb) {
    const double x = c + o.sigma_levels * normal.next();
    c = static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L));
  }
}

std::vector<std::uint16_t> quantise_depth(const std::vector<double>& z_m, double depth_scale) {
  std::vector<std::uint16_t> out(z_m.size(), 0);
  for (std::size_t i = 0; i < z_m.size(); ++i) {
    if (!(z_m[i] > 0.0)) continue;
    const long q = std::lround(z_m[i] / depth_scale);
    if (q >= 1 && q <= 65535) out[i] = static_cast<std::uint16_t>(q);
  }
  return out;
}

}  // namespace mog::physics::detail
