#include "mog/perception/png_codec.hpp"

// libpng itself, not OpenCV's imgcodecs: Debian's imgcodecs pulls in GDAL, GDCM and some
// 130 shared libraries, whose loading made every mog process (and `import mog`) start about
// 0.1 s of CPU (0.4 s of wall time on a busy machine) slower; libpng is what imgcodecs
// decodes PNGs with.

#include <png.h>

#include <bit>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>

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

// libpng's input: the bytes in memory.
struct Source {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t at = 0;
};

// libpng's output: appended to a string (a failed allocation is noted, not thrown
// through libpng's C frames).
struct Sink {
  std::string* out = nullptr;
  bool failed = false;
};

struct ErrorText {
  char text[200] = "";
};

void read_bytes(png_structp png, png_bytep out, std::size_t n) {
  auto* s = static_cast<Source*>(png_get_io_ptr(png));
  if (n > s->size - s->at) png_error(png, "the data ends early");
  std::memcpy(out, s->data + s->at, n);
  s->at += n;
}

void write_bytes(png_structp png, png_bytep data, std::size_t n) {
  auto* s = static_cast<Sink*>(png_get_io_ptr(png));
  if (s->failed) return;
  try {
    s->out->append(reinterpret_cast<const char*>(data), n);
  } catch (...) {
    s->failed = true;
  }
}

void flush_nothing(png_structp) {}

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* e = static_cast<ErrorText*>(png_get_error_ptr(png));
  std::snprintf(e->text, sizeof e->text, "%s", message);
  png_longjmp(png, 1);
}

// libpng's warnings (a bad ancillary chunk's CRC, ...) are not the user's concern: nothing
// is printed on standard error.
void on_warning(png_structp, png_const_charp) {}

// Reads the whole image into `rows` (one pointer per row, each `row_bytes` long): 8-bit RGB
// (palettes expanded, alpha stripped) or, with `depth`, 16-bit grey in the host's byte
// order. No transformation of the values (no gamma). libpng reports errors by longjmp, so
// nothing here has a destructor; false with `error` set on failure.
bool read_rows(Source* src, bool depth, png_bytep* rows, std::size_t row_bytes, ErrorText* error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, error, on_error, on_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, src, read_bytes);
  png_read_info(png, info);
  if (depth) {
    if (std::endian::native == std::endian::little) png_set_swap(png);
  } else {
    if (png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    png_set_strip_alpha(png);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != row_bytes) png_error(png, "its rows do not have the size its header says");
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

// Writes an 8-bit RGB or (with `depth`) a 16-bit grey image of host-order values.
bool write_rows(Sink* sink, int width, int height, bool depth, png_bytep* rows, ErrorText* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, on_error, on_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, write_bytes, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), depth ? 16 : 8,
               depth ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  // zlib level 3: most of level 9's size at a fraction of its time.
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  if (depth && std::endian::native == std::endian::little) png_set_swap(png);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// decodes into `pixels` (width * height * channels values of T) or throws naming `source`.
template <typename T>
void decode(std::string_view png, const std::string& source, const PngHeader& h, bool depth, std::size_t channels,
            std::vector<T>& pixels) {
  const std::size_t row_values = static_cast<std::size_t>(h.width) * channels;
  pixels.assign(row_values * h.height, T{});
  std::vector<png_bytep> rows(h.height);
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = reinterpret_cast<png_bytep>(pixels.data() + r * row_values);
  Source src{reinterpret_cast<const unsigned char*>(png.data()), png.size(), 0};
  ErrorText error;
  if (!read_rows(&src, depth, rows.data(), row_values * sizeof(T), &error)) {
    throw InputError(source, {},
                     "is a truncated or corrupt PNG image (" + kind(h) + (error.text[0] != '\0' ? ": " + std::string(error.text) : "") + ")");
  }
}

template <typename T>
std::string encode(int width, int height, bool depth, std::size_t channels, const std::vector<T>& pixels) {
  const std::size_t row_values = static_cast<std::size_t>(width) * channels;
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  // libpng reads the rows without changing them (its transformations work on a copy).
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = reinterpret_cast<png_bytep>(const_cast<T*>(pixels.data() + r * row_values));
  std::string out;
  Sink sink{&out};
  ErrorText error;
  if (!write_rows(&sink, width, height, depth, rows.data(), &error) || sink.failed) {
    throw std::runtime_error("libpng could not encode a PNG image: " + std::string(sink.failed ? "out of memory" : error.text));
  }
  return out;
}

}  // namespace

ColorImage decode_color_png(std::string_view png, const std::string& source) {
  const PngHeader h = read_header(png, source);
  const bool colour = h.color_type == 2 || h.color_type == 6 || h.color_type == 3;
  if (!colour || (h.bit_depth != 8 && h.color_type != 3)) {
    throw InputError(source, {}, "colour must be an 8-bit RGB PNG, got " + kind(h));
  }
  ColorImage out;
  out.width = static_cast<int>(h.width);
  out.height = static_cast<int>(h.height);
  decode(png, source, h, false, 3, out.rgb);
  return out;
}

DepthImage decode_depth_png(std::string_view png, const std::string& source) {
  const PngHeader h = read_header(png, source);
  if (h.color_type != 0 || h.bit_depth != 16) {
    throw InputError(source, {},
                     "depth must be a 16-bit single-channel PNG, got " +
                         (h.color_type == 0 ? std::to_string(h.bit_depth) + "-bit" : kind(h)));
  }
  DepthImage out;
  out.width = static_cast<int>(h.width);
  out.height = static_cast<int>(h.height);
  decode(png, source, h, true, 1, out.depth);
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

}  // namespace

std::string encode_color_png(int width, int height, const std::vector<std::uint8_t>& rgb) {
  check_size(width, height, rgb.size(), 3, "encode_color_png");
  return encode(width, height, false, 3, rgb);
}

std::string encode_depth_png(int width, int height, const std::vector<std::uint16_t>& depth) {
  check_size(width, height, depth.size(), 1, "encode_depth_png");
  return encode(width, height, true, 1, depth);
}

}  // namespace mog::perception
