#pragma once
// One RGB-D frame as camera drivers deliver it: an 8-bit RGB image and a registered
// 16-bit depth image of the same size and intrinsics, with its camera.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mog/model/camera.hpp"

namespace mog::model {

/// Row-major images, top-left pixel first. depth[i] * camera.depth_scale is the depth
/// along the optical axis (m); 0 is no reading. Copyable value type.
struct RgbdFrame {
  CameraModel camera;
  std::vector<std::uint8_t> color;   ///< width * height * 3: R, G, B
  std::vector<std::uint16_t> depth;  ///< width * height

  [[nodiscard]] std::size_t pixels() const {
    return static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  }
  /// True when both images have the camera's size.
  [[nodiscard]] bool consistent() const { return color.size() == 3 * pixels() && depth.size() == pixels(); }
};

}  // namespace mog::model
