#pragma once
// An independent source of RGB-D frames whose truth is known: an exact CPU ray-caster of
// the scene's prisms on a finite table above a floor, seen by a pinhole camera (with
// its distortion). Depth is along the optical axis; colour is each surface's colour with
// Lambert shading from one light direction; optional seeded Astra-like noise: depth
// sigma k z^2 and 1 mm quantisation, dropouts at depth edges, the projector's shadow
// band, random holes, colour noise.

#include <cstdint>

#include "mog/model/camera.hpp"
#include "mog/model/color.hpp"
#include "mog/model/rgbd_frame.hpp"
#include "mog/model/scene.hpp"

namespace mog::perception::testing {

/// What the ray-caster draws. Lengths in m, table frame (z up, table top z = 0).
struct SyntheticOptions {
  model::Rgb table_color{200, 196, 188};
  double table_size_x_m = 0.7;  ///< the table top, centred on the table frame's origin
  double table_size_y_m = 0.5;
  double floor_below_m = 0.75;  ///< the floor this far below the table top
  model::Rgb floor_color{70, 70, 76};
  model::Vec3 light_direction{0.3, -0.25, 1.0};  ///< towards the light (normalised inside)
  double ambient = 0.45;
  double diffuse = 0.55;
  /// Colour sampled on a 2 x 2 grid per pixel and averaged (edges blend as a real
  /// sensor's do); depth is the pixel centre's.
  bool antialias = true;

  bool noise = false;              ///< all of the following only when true
  std::uint64_t seed = 1;
  double depth_sigma_per_m2 = 0.0014;  ///< sigma(z) = k z^2 (1/m): 1 mm at 0.85 m
  double edge_dropout = 0.5;           ///< probability of no reading at a depth edge (> 10 mm step)
  double projector_baseline_m = 0.075; ///< projector this far along the camera's +x; 0: no shadow band
  double hole_share = 0.003;           ///< share of pixels without a reading at random
  double color_sigma = 2.0;            ///< colour noise per channel (8-bit units)
};

/// The frame of `scene` seen by `camera` (its true pose); the frame's camera is `camera`
/// (tests replace it by a nominal one to model a calibration error).
model::RgbdFrame render_synthetic(const model::Scene& scene, const model::CameraModel& camera,
                                  const SyntheticOptions& options = {});

}  // namespace mog::perception::testing
