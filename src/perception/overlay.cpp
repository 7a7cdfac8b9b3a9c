#include "mog/perception/overlay.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "mog/perception/png_codec.hpp"

namespace mog::perception {

namespace {

// Pixels of a polygon at height z (table frame), or false when a corner is behind the camera.
bool project_ring(const model::CameraModel& cam, const model::Transform3& camera_from_table,
                  const geom::ConvexPolygon& ring, double z, std::vector<std::array<double, 2>>& out) {
  out.clear();
  for (const geom::Vec2 v : ring.vertices()) {
    const model::Vec3 p = model::transform_point(camera_from_table, {v.x, v.y, z});
    if (p.z <= 1e-3) return false;
    out.push_back(model::project(cam, p));
  }
  return true;
}

}  // namespace

std::vector<OverlayOutline> overlay_outlines(const model::CameraModel& cam, const Perception& perception,
                                             const model::Scene* reference) {
  const model::Transform3 camera_from_table = model::inverse_rigid(perception.plane.table_from_camera);
  std::vector<OverlayOutline> out;
  OverlayOutline o;
  if (reference != nullptr) {
    for (const model::SceneObject& r : reference->objects()) {
      o = {OverlayOutline::Kind::reference, r.id(), {}, {}};
      if (project_ring(cam, camera_from_table, r.footprint(), r.shape().height_m, o.pixels)) out.push_back(o);
    }
  }
  for (const model::SceneObject& e : perception.scene.objects()) {
    o = {OverlayOutline::Kind::bottom, e.id(), {}, {}};
    if (project_ring(cam, camera_from_table, e.footprint(), 0.0, o.pixels)) out.push_back(o);
    o = {OverlayOutline::Kind::top, e.id(), {}, {}};
    if (project_ring(cam, camera_from_table, e.footprint(), e.shape().height_m, o.pixels)) {
      const geom::Vec2 c = e.footprint().centroid();
      const model::Vec3 p = model::transform_point(camera_from_table, {c.x, c.y, e.shape().height_m});
      o.label = model::project(cam, p);
      out.push_back(o);
    }
  }
  return out;
}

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
  const double scale = options.scale;
  // image pixel (u, v) to the drawing's, with 4 bits of sub-pixel precision
  auto at = [&](const std::array<double, 2>& uv) {
    return cv::Point(static_cast<int>(std::lround(((uv[0] + 0.5 - crop.x) * scale - 0.5) * 16.0)),
                     static_cast<int>(std::lround(((uv[1] + 0.5 - crop.y) * scale - 0.5) * 16.0)));
  };
  const std::vector<OverlayOutline> outlines = overlay_outlines(cam, perception, reference);
  for (const OverlayOutline& o : outlines) {
    std::vector<cv::Point> pts;
    for (const auto& uv : o.pixels) pts.push_back(at(uv));
    const cv::Scalar colour = o.kind == OverlayOutline::Kind::reference ? cv::Scalar(255, 255, 255)
                              : o.kind == OverlayOutline::Kind::bottom  ? cv::Scalar(0, 0, 0)
                                                                        : cv::Scalar(0, 255, 255);
    cv::polylines(img, pts, true, colour, 1, cv::LINE_AA, 4);
  }
  for (const OverlayOutline& o : outlines) {
    if (o.kind != OverlayOutline::Kind::top) continue;
    const cv::Point c = at(o.label);
    const cv::Point where(c.x / 16 - 3 * static_cast<int>(o.id.size()), c.y / 16 + 3);
    cv::putText(img, o.id, where, cv::FONT_HERSHEY_PLAIN, 0.7, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    cv::putText(img, o.id, where, cv::FONT_HERSHEY_PLAIN, 0.7, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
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
