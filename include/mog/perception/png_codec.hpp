#pragma once
// PNG images held in memory, both ways: the 8-bit RGB colour image and the 16-bit
// single-channel depth image of an RGB-D frame, as camera drivers record them. No file
// I/O here (io/rgbd_files.hpp reads and writes the files).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mog::perception {

/// A colour image: row-major, top-left pixel first, R, G, B per pixel (8 bits each).
struct ColorImage {
  int width = 0;   ///< pixels
  int height = 0;  ///< pixels
  std::vector<std::uint8_t> rgb;  ///< width * height * 3
};

/// A depth image: row-major, top-left pixel first, one 16-bit value per pixel (in units of
/// the camera's depth_scale; 0 is no reading).
struct DepthImage {
  int width = 0;   ///< pixels
  int height = 0;  ///< pixels
  std::vector<std::uint16_t> depth;  ///< width * height
};

/// Largest width or height decoded (pixels), as model::validate_camera allows.
inline constexpr int kMaxImageSide = 8192;

/// Decodes a PNG into 8-bit RGB. Accepts 8-bit RGB, 8-bit RGBA (alpha dropped) and
/// palette images. Throws InputError naming `source` and what was found for anything else
/// (not a PNG, corrupt data, grey, 16-bit colour, a side above kMaxImageSide), e.g.
/// "colour must be an 8-bit RGB PNG, got 8-bit grey".
ColorImage decode_color_png(std::string_view png, const std::string& source);

/// Decodes a 16-bit single-channel (grey) PNG. Throws InputError naming `source` for
/// anything else, e.g. "depth must be a 16-bit single-channel PNG, got 8-bit".
DepthImage decode_depth_png(std::string_view png, const std::string& source);

/// The PNG (8-bit RGB) of `rgb` (width * height * 3 bytes, R, G, B); throws
/// std::invalid_argument when the sizes disagree.
std::string encode_color_png(int width, int height, const std::vector<std::uint8_t>& rgb);

/// The PNG (16-bit grey) of `depth` (width * height values); throws std::invalid_argument
/// when the sizes disagree.
std::string encode_depth_png(int width, int height, const std::vector<std::uint16_t>& depth);

}  // namespace mog::perception
