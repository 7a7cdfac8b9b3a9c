#pragma once
// What an Astra-like structured-light RGB-D sensor does to the ideal images (the numbers
// and their sources: DepthNoise, ColorNoise and docs/perception.md). Each step draws from
// the generator in a fixed order, so a seed gives one frame. No MuJoCo types here.

#include <cstdint>
#include <vector>

#include "camera_image.hpp"
#include "mog/model/rng.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace mog::physics::detail {

/// Removes the depth of surfaces the projector cannot light: it sits baseline_m along the
/// camera's +x axis (negative: -x), so behind every nearer edge a band of the farther
/// surface, f * b * (1/z_near - 1/z_far) pixels wide, on the side away from the projector,
/// gets no pattern. `image` is an ideal pinhole image of `view` (rows are epipolar lines).
void drop_projector_shadows(MetricImage& image, const PinholeView& view, double baseline_m);

/// Drops, each with probability edge_dropout_probability, the depth of pixels within
/// edge_band_px of a depth step larger than edge_jump_m.
void drop_edges(MetricImage& image, const DepthNoise& noise, model::Rng& rng);

/// Random holes, axial noise and the sensor's range on the depth (in that order).
void add_depth_noise(MetricImage& image, const DepthNoise& noise, model::Rng& rng);

/// Normal noise on every colour channel.
void add_color_noise(MetricImage& image, const ColorNoise& noise, model::Rng& rng);

/// Depth in units of `depth_scale` (m per unit), rounded; 0 where there is no reading or
/// the depth exceeds the 16-bit range.
std::vector<std::uint16_t> quantise_depth(const std::vector<double>& z_m, double depth_scale);

}  // namespace mog::physics::detail
