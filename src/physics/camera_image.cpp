#include "camera_image.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "mog/model/input_error.hpp"

namespace mog::physics::detail {

namespace {

constexpr int kMargin = 2;
// how close (pixels) an undistorted ray must project back onto its pixel.
constexpr double kInverseTolerance = 0.01;

std::uint8_t lerp_channel(double a, double b, double c, double d, double tx, double ty) {
  const double top = a + (b - a) * tx;
  const double bottom = c + (d - c) * tx;
  return static_cast<std::uint8_t>(std::clamp(std::lround(top + (bottom - top) * ty), 0L, 255L));
}

}  // namespace

Resampling plan_resampling(const model::CameraModel& c) {
  Resampling r;
  const bool square = std::abs(c.fx() - c.fy()) <= 1e-12 * c.fx();
  if (square && !c.distorted()) {
    r.view = {c.width, c.height, c.fx(), c.cx(), c.cy()};
    return r;
  }
  r.direct = false;
  const double f = std::max(c.fx(), c.fy());
  const std::size_t n = static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height);
  r.map_u.resize(n);
  r.map_v.resize(n);
  double x0 = std::numeric_limits<double>::infinity();
  double x1 = -x0;
  double y0 = x0;
  double y1 = -x0;
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const model::Vec3 ray = model::back_project(c, u, v, 1.0);
      // undistortion converged when the ray projects back onto the pixel.
      const std::array<double, 2> back = model::project(c, ray);
      if (!std::isfinite(ray.x) || !std::isfinite(ray.y) || !(std::hypot(back[0] - u, back[1] - v) < kInverseTolerance)) {
        throw InputError("camera", "D",
                         "the distortion has no inverse at pixel (" + std::to_string(u) + ", " + std::to_string(v) +
                             "): no ray is seen there");
      }
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(c.width) + static_cast<std::size_t>(u);
      r.map_u[i] = ray.x;
      r.map_v[i] = ray.y;
      x0 = std::min(x0, ray.x);
      x1 = std::max(x1, ray.x);
      y0 = std::min(y0, ray.y);
      y1 = std::max(y1, ray.y);
    }
  }
  const double width = std::ceil((x1 - x0) * f) + 2 * kMargin + 1;
  const double height = std::ceil((y1 - y0) * f) + 2 * kMargin + 1;
  if (width > kMaxRenderSide || height > kMaxRenderSide) {
    throw InputError("camera", "D",
                     "the distortion is too strong to render: the undistorted view would be " + format_number(width) + " x " +
                         format_number(height) + " pixels (at most " + std::to_string(kMaxRenderSide) + ")");
  }
  r.view = {static_cast<int>(width), static_cast<int>(height), f, kMargin - x0 * f, kMargin - y0 * f};
  for (std::size_t i = 0; i < n; ++i) {
    r.map_u[i] = f * r.map_u[i] + r.view.cx;
    r.map_v[i] = f * r.map_v[i] + r.view.cy;
  }
  return r;
}

MetricImage resample(const MetricImage& in, const Resampling& r, int width, int height) {
  MetricImage out;
  out.width = width;
  out.height = height;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out.rgb.assign(3 * n, 0);
  out.z_m.assign(n, 0.0);
  const auto at = [&](int u, int v) { return static_cast<std::size_t>(v) * static_cast<std::size_t>(in.width) + static_cast<std::size_t>(u); };
  for (std::size_t i = 0; i < n; ++i) {
    const double u = r.map_u[i];
    const double v = r.map_v[i];
    if (!(u >= 0.0 && v >= 0.0 && u <= in.width - 1 && v <= in.height - 1)) continue;
    // depth: the nearest rendered pixel.
    out.z_m[i] = in.z_m[at(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v)))];
    // colour: bilinear between the four around.
    const int u0 = std::min(static_cast<int>(u), in.width - 2);
    const int v0 = std::min(static_cast<int>(v), in.height - 2);
    const double tx = u - u0;
    const double ty = v - v0;
    const std::size_t a = 3 * at(u0, v0);
    const std::size_t b = 3 * at(u0 + 1, v0);
    const std::size_t c = 3 * at(u0, v0 + 1);
    const std::size_t d = 3 * at(u0 + 1, v0 + 1);
    for (std::size_t k = 0; k < 3; ++k) {
      out.rgb[3 * i + k] = lerp_channel(in.rgb[a + k], in.rgb[b + k], in.rgb[c + k], in.rgb[d + k], tx, ty);
    }
  }
  return out;
}

}  // namespace mog::physics::detail
