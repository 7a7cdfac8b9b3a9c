#pragma once
// The estimate drawn over the frame's colour image: each object's bottom and top
// outlines projected into the image through the corrected camera, and its id; and
// optionally a reference scene (the expected or true objects) in thin outlines.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mog/model/rgbd_frame.hpp"
#include "mog/model/scene.hpp"
#include "mog/perception/perceive.hpp"

namespace mog::perception {

/// One outline of the overlay in image pixels (x right, y down; pixel (0, 0) the centre
/// of the top-left pixel).
struct OverlayOutline {
  enum class Kind : std::uint8_t {
    reference,  ///< a reference object's top
    bottom,     ///< an estimated object's footprint on the table
    top,        ///< an estimated object's top face
  };
  Kind kind = Kind::top;
  std::string id;
  std::vector<std::array<double, 2>> pixels;
  std::array<double, 2> label{};  ///< the top's centroid, for the id (top outlines)
};

/// The outlines of the overlay: the reference objects' tops, then each estimated
/// object's bottom and top, projected through the corrected camera
/// (perception.plane.table_from_camera); outlines with a corner behind the camera are
/// left out.
std::vector<OverlayOutline> overlay_outlines(const model::CameraModel& camera, const Perception& perception,
                                             const model::Scene* reference = nullptr);

/// What part of the image is drawn, and how large.
struct OverlayOptions {
  int scale = 1;  ///< each image pixel becomes scale x scale pixels (1..8)
  /// The drawn part of the image (pixels); a width or height of 0: the whole image.
  int crop_x = 0;
  int crop_y = 0;
  int crop_width = 0;
  int crop_height = 0;
};

/// An RGB8 image (row-major, top-left first; `width` x `height` pixels): the colour
/// image, or its crop, scaled, with the outlines. Objects behind the camera are skipped.
struct OverlayImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};
OverlayImage draw_overlay(const model::RgbdFrame& frame, const Perception& perception,
                          const model::Scene* reference = nullptr, const OverlayOptions& options = {});

/// draw_overlay encoded as a PNG file's bytes.
std::vector<std::uint8_t> overlay_png(const model::RgbdFrame& frame, const Perception& perception,
                                      const model::Scene* reference = nullptr, const OverlayOptions& options = {});

}  // namespace mog::perception
