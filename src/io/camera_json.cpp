#include "mog/io/camera_json.hpp"

#include "mog/io/file_io.hpp"
#include "mog/model/input_error.hpp"

namespace mog::io {

namespace {

// `n` numbers at `path`, into `out`; `what` says what they are in the message.
template <std::size_t N>
void read_numbers(const Json& j, const std::string& path, std::array<double, N>& out, const char* what) {
  if (!j.is_array() || j.size() != N) {
    throw InputError({}, path, "must be " + std::to_string(N) + " numbers " + what + ", got " + brief(j));
  }
  for (std::size_t i = 0; i < N; ++i) out[i] = require_number(j[i], path_index(path, i));
}

int read_side(const Json& doc, const char* key) {
  const std::uint64_t v = require_uint(require_field(doc, key, ""), key);
  // validate_camera names the allowed range; this only keeps the value an int.
  if (v > 1000000) throw InputError({}, key, "must be 16..8192 pixels, got " + std::to_string(v));
  return static_cast<int>(v);
}

}  // namespace

model::CameraModel camera_from_json(const Json& doc, const std::string& source) {
  try {
    require_object(doc, "(document)");
    reject_unknown_keys(doc, {"width", "height", "K", "D", "depth_scale", "table_from_camera"}, "");
    model::CameraModel c;
    c.width = read_side(doc, "width");
    c.height = read_side(doc, "height");
    read_numbers(require_field(doc, "K", ""), "K", c.K, "[fx, 0, cx, 0, fy, cy, 0, 0, 1] (row-major, pixels)");
    if (const Json* d = optional_field(doc, "D")) read_numbers(*d, "D", c.D, "[k1, k2, p1, p2, k3] (OpenCV's distortion)");
    c.depth_scale = require_number(require_field(doc, "depth_scale", ""), "depth_scale");
    const Json& x = require_field(doc, "table_from_camera", "");
    if (!x.is_array() || x.size() != 4) {
      throw InputError({}, "table_from_camera", "must be 4 rows of 4 numbers (a 4 x 4 rigid transform), got " + brief(x));
    }
    for (std::size_t r = 0; r < 4; ++r) {
      std::array<double, 4> row{};
      read_numbers(x[r], path_index("table_from_camera", r), row, "(a row of the 4 x 4 transform)");
      for (std::size_t k = 0; k < 4; ++k) c.table_from_camera[4 * r + k] = row[k];
    }
    model::validate_camera(c, source);
    return c;
  } catch (const InputError& e) {
    throw e.source().empty() ? e.with_source(source) : e;
  }
}

model::CameraModel parse_camera(std::string_view text, const std::string& source) {
  return camera_from_json(parse_json(text, source), source);
}

model::CameraModel load_camera(const std::string& path) { return parse_camera(read_text_file(path), path); }

Json camera_to_json(const model::CameraModel& c) {
  Json j = Json::object();
  j["width"] = c.width;
  j["height"] = c.height;
  j["K"] = c.K;
  j["depth_scale"] = c.depth_scale;
  Json rows = Json::array();
  for (std::size_t r = 0; r < 4; ++r) {
    rows.push_back({c.table_from_camera[4 * r], c.table_from_camera[4 * r + 1], c.table_from_camera[4 * r + 2],
                    c.table_from_camera[4 * r + 3]});
  }
  j["table_from_camera"] = std::move(rows);
  if (c.distorted()) j["D"] = c.D;
  return j;
}

}  // namespace mog::io
