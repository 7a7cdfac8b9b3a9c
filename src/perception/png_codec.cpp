#include "mog/perception/png_codec.hpp"

#include <cstring>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "mog/model/input_error.hpp"

namespace mog::perception {

namespace {

// what the PNG's header (its IHDR chunk) says; read before decoding so that a wrong kind
// of image is named exactly and a huge one is refused without being decoded.
struct PngHeader {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  int bit_depth = 0;
  int color_type = 0;  // 0 grey, 2 RGB, 3 palette, 4 grey + alpha, 6 RGBA
};

std::uint32_t big_endian(std::string_view b, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<std::uint8_t>(b[at + i]);
  return v;
}

PngHeader read_header(std::string_view png, const std::string& source) {
  static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (png.empty()) throw InputError(source, {}, "is empty, not a PNG image");
  if (png.size() < 8 || std::memcmp(png.data(), kSignature, 8) != 0) throw InputError(source, {}, "is not a PNG image");
  if (png.size() < 33 || png.substr(12, 4) != "IHDR") throw InputError(source, {}, "is a truncated or corrupt PNG image (no header)");
  PngHeader h;
  h.width = big_endian(png, 16);
  h.height = big_endian(png, 20);
  h.bit_depth = static_cast<std::uint8_t>(png[24]);
  h.color_type = static_cast<std::uint8_t>(png[25]);
  // every chunk whole, up to IEND: a truncated file is named here, before the decoder
  // (which would also complain on standard error).
  std::size_t at = 8;
  bool end = false;
  while (!end) {
    if (png.size() - at < 12) throw InputError(source, {}, "is a truncated or corrupt PNG image (it ends before its IEND chunk)");
    const std::uint32_t length = big_endian(png, at);
    if (length > png.size() - at - 12) throw InputError(source, {}, "is a truncated or corrupt PNG image (a chunk runs past its end)");
    end = png.substr(at + 4, 4) == "IEND";
    at += 12 + static_cast<std::size_t>(length);
  }
  if (h.width == 0 || h.height == 0 || h.width > static_cast<std::uint32_t>(kMaxImageSide) ||
      h.height > static_cast<std::uint32_t>(kMaxImageSide)) {
    throw InputError(source, {},
                     "is " + std::to_string(h.width) + " x " + std::to_string(h.height) + " pixels; images of 1.." +
                         std::to_string(kMaxImageSide) + " pixels a side are accepted");
  }
  return h;
}

// "8-bit grey", "16-bit RGB", ...
std::string kind(const PngHeader& h) {
  const char* type = "unknown colour type";
  switch (h.color_type) {
    case 0: type = "grey"; break;
    case 2: type = "RGB"; break;
    case 3: type = "palette"; break;
    case 4: type = "grey with alpha"; break;
    case 6: type = "RGBA"; break;
    default: break;
  }
  return std::to_string(h.bit_depth) + "-bit " + type;
}

cv::Mat decode(std::string_view png, const std::string& source, const PngHeader& h) {
  cv::Mat image;
  try {
    const cv::Mat bytes(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data()));
    image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) throw InputError(source, {}, "is a truncated or corrupt PNG image (" + kind(h) + ")");
  if (image.cols != static_cast<int>(h.width) || image.rows != static_cast<int>(h.height)) {
    throw InputError(source, {}, "is a corrupt PNG image: its header and its data disagree on the size");
  }
  return image;
}

}  // namespace

ColorImage decode_color_png(std::string_view png, const std::string& source) {
  const PngHeader h = read_header(png, source);
  const bool colour = h.color_type == 2 || h.color_type == 6 || h.color_type == 3;
  if (!colour || h.bit_depth != 8) throw InputError(source, {}, "colour must be an 8-bit RGB PNG, got " + kind(h));
  const cv::Mat image = decode(png, source, h);
  cv::Mat rgb;
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
  } else if (image.type() == CV_8UC4) {
    cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGB);
  } else {
    throw InputError(source, {}, "colour must be an 8-bit RGB PNG, got " + kind(h) + " decoding to " +
                                     std::to_string(image.channels()) + " channels");
  }
  ColorImage out;
  out.width = rgb.cols;
  out.height = rgb.rows;
  out.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return out;
}

DepthImage decode_depth_png(std::string_view png, const std::string& source) {
  const PngHeader h = read_header(png, source);
  if (h.color_type != 0 || h.bit_depth != 16) {
    throw InputError(source, {},
                     "depth must be a 16-bit single-channel PNG, got " +
                         (h.color_type == 0 ? std::to_string(h.bit_depth) + "-bit" : kind(h)));
  }
  const cv::Mat image = decode(png, source, h);
  if (image.type() != CV_16UC1) throw InputError(source, {}, "depth must be a 16-bit single-channel PNG, got " + kind(h));
  DepthImage out;
  out.width = image.cols;
  out.height = image.rows;
  out.depth.resize(image.total());
  for (int r = 0; r < image.rows; ++r) {
    std::memcpy(out.depth.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(image.cols), image.ptr<std::uint16_t>(r),
                static_cast<std::size_t>(image.cols) * sizeof(std::uint16_t));
  }
  return out;
}

namespace {

void check_size(int width, int height, std::size_t values, std::size_t per_pixel, const char* what) {
  if (width <= 0 || height <= 0 ||
      values != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * per_pixel) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(values) + " values for a " + std::to_string(width) +
                                " x " + std::to_string(height) + " image");
  }
}

std::string encode(const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) throw std::runtime_error("OpenCV could not encode a PNG image");
  return {bytes.begin(), bytes.end()};
}

}  // namespace

std::string encode_color_png(int width, int height, const std::vector<std::uint8_t>& rgb) {
  check_size(width, height, rgb.size(), 3, "encode_color_png");
  const cv::Mat view(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  return encode(bgr);
}

std::string encode_depth_png(int width, int height, const std::vector<std::uint16_t>& depth) {
  check_size(width, height, depth.size(), 1, "encode_depth_png");
  return encode(cv::Mat(height, width, CV_16UC1, const_cast<std::uint16_t*>(depth.data())));
}

}  // namespace mog::perception
