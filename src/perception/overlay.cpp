#include "mog/perception/overlay.hpp"

#include "mog/perception/png_codec.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace mog::perception {

namespace {

// Pixels of a polygon at height z (table frame), or false when a corner is behind the camera.
bool project_ring(const model::CameraModel& cam, const model::Transform3& camera_from_table,
                  const geom::ConvexPolygon& ring, double z, const cv::Point2d& origin, double scale,
                  std::vector<cv::Point>& out) {
  out.clear();
  for (const geom::Vec2 v : ring.vertices()) {
    const model::Vec3 p = model::transform_point(camera_from_table, {v.x, v.y, z});
    if (p.z <= 1e-3) return false;
    const auto uv = model::project(cam, p);
    // 4 bits of sub-pixel precision for cv::polylines
    out.emplace_back(static_cast<int>(std::lround(((uv[0] + 0.5 - origin.x) * scale - 0.5) * 16.0)),
                     static_cast<int>(std::lround(((uv[1] + 0.5 - origin.y) * scale - 0.5) * 16.0)));
  }
  return true;
}

}  // namespace

OverlayImage draw_overlay(const model::RgbdFrame& frame, const Perception& perception, const model::Scene* reference,
                          const OverlayOptions& options) {
  if (!frame.consistent()) throw std::invalid_argument("draw_overlay: the frame's images disagree with its camera");
  if (options.scale < 1 || options.scale > 8) throw std::invalid_argument("draw_overlay: scale must be 1..8");
  const model::CameraModel& cam = frame.camera;
  cv::Mat whole(cam.height, cam.width, CV_8UC3, const_cast<std::uint8_t*>(frame.color.data()));
  cv::Rect crop(0, 0, cam.width, cam.height);
  if (options.crop_width > 0 && options.crop_height > 0) {
    crop = cv::Rect(options.crop_x, options.crop_y, options.crop_width, options.crop_height) & crop;
    if (crop.area() == 0) throw std::invalid_argument("draw_overlay: the crop lies outside the image");
  }
  cv::Mat img;
  cv::resize(whole(crop), img, cv::Size(), options.scale, options.scale, cv::INTER_NEAREST);
  const cv::Point2d origin(crop.x, crop.y);
  const double scale = options.scale;
  const model::Transform3 camera_from_table = model::inverse_rigid(perception.plane.table_from_camera);
  std::vector<cv::Point> pts;
  if (reference != nullptr) {
    for (const model::SceneObject& o : reference->objects()) {
      if (project_ring(cam, camera_from_table, o.footprint(), o.shape().height_m, origin, scale, pts)) {
        cv::polylines(img, pts, true, cv::Scalar(255, 255, 255), 1, cv::LINE_AA, 4);
      }
    }
  }
  for (const model::SceneObject& o : perception.scene.objects()) {
    if (project_ring(cam, camera_from_table, o.footprint(), 0.0, origin, scale, pts)) {
      cv::polylines(img, pts, true, cv::Scalar(0, 0, 0), 1, cv::LINE_AA, 4);
    }
    if (project_ring(cam, camera_from_table, o.footprint(), o.shape().height_m, origin, scale, pts)) {
      cv::polylines(img, pts, true, cv::Scalar(0, 255, 255), 1, cv::LINE_AA, 4);
      const geom::Vec2 c = o.footprint().centroid();
      const model::Vec3 p = model::transform_point(camera_from_table, {c.x, c.y, o.shape().height_m});
      const auto uv = model::project(cam, p);
      const cv::Point at(static_cast<int>((uv[0] - origin.x) * scale) - 3 * static_cast<int>(o.id().size()),
                         static_cast<int>((uv[1] - origin.y) * scale) + 3);
      cv::putText(img, o.id(), at, cv::FONT_HERSHEY_PLAIN, 0.7, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
      cv::putText(img, o.id(), at, cv::FONT_HERSHEY_PLAIN, 0.7, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  return {img.cols, img.rows, std::vector<std::uint8_t>(img.data, img.data + img.total() * 3)};
}

std::vector<std::uint8_t> overlay_png(const model::RgbdFrame& frame, const Perception& perception,
                                      const model::Scene* reference, const OverlayOptions& options) {
  const OverlayImage o = draw_overlay(frame, perception, reference, options);
  const std::string png = encode_color_png(o.width, o.height, o.rgb);
  return {png.begin(), png.end()};
}

}  // namespace mog::perception
