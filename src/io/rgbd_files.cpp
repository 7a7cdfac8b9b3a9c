#include "mog/io/rgbd_files.hpp"

#include <filesystem>
#include <stdexcept>
#include <tuple>

#include "mog/io/camera_json.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/json_write.hpp"
#include "mog/model/input_error.hpp"
#include "mog/perception/png_codec.hpp"

namespace mog::io {

namespace {

// an image's size against the camera file's.
void check_against_camera(int width, int height, const std::string& image_path, const model::CameraModel& c,
                          const std::string& camera_path) {
  if (width != c.width) {
    throw InputError(image_path, "width",
                     "is " + std::to_string(width) + " pixels, the camera (" + camera_path + ") says " + std::to_string(c.width));
  }
  if (height != c.height) {
    throw InputError(image_path, "height",
                     "is " + std::to_string(height) + " pixels, the camera (" + camera_path + ") says " + std::to_string(c.height));
  }
}

}  // namespace

model::RgbdFrame load_rgbd_frame(const std::string& color_path, const std::string& depth_path, const std::string& camera_path) {
  perception::ColorImage color = perception::decode_color_png(read_text_file(color_path), color_path);
  perception::DepthImage depth = perception::decode_depth_png(read_text_file(depth_path), depth_path);
  if (depth.width != color.width || depth.height != color.height) {
    throw InputError(depth_path, "size",
                     "is " + std::to_string(depth.width) + " x " + std::to_string(depth.height) + " pixels, the colour image (" +
                         color_path + ") is " + std::to_string(color.width) + " x " + std::to_string(color.height) +
                         "; a registered frame has one size");
  }
  model::RgbdFrame frame;
  frame.camera = load_camera(camera_path);
  check_against_camera(color.width, color.height, color_path, frame.camera, camera_path);
  frame.color = std::move(color.rgb);
  frame.depth = std::move(depth.depth);
  return frame;
}

Json write_rgbd_frame(const model::RgbdFrame& frame, const std::string& dir) {
  if (!frame.consistent()) {
    throw std::invalid_argument("write_rgbd_frame: the images do not have the camera's size " + std::to_string(frame.camera.width) +
                                " x " + std::to_string(frame.camera.height));
  }
  const std::string color = perception::encode_color_png(frame.camera.width, frame.camera.height, frame.color);
  const std::string depth = perception::encode_depth_png(frame.camera.width, frame.camera.height, frame.depth);
  const std::string camera = to_pretty_json(camera_to_json(frame.camera));
  ensure_writable_directory(dir);
  const auto in_dir = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  Json files = Json::object();
  for (const auto& [key, name, content] : {std::tuple{"color", kColorFile, &color}, std::tuple{"depth", kDepthFile, &depth},
                                           std::tuple{"camera", kCameraFile, &camera}}) {
    const std::string path = in_dir(name);
    write_file_atomic(path, *content);
    files[key] = path;
  }
  return files;
}

}  // namespace mog::io
