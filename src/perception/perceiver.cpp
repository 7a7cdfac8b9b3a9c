#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "assignment.hpp"
#include "evidence.hpp"
#include "footprint_search.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/observation.hpp"
#include "mog/model/timing.hpp"
#include "mog/perception/perceive.hpp"
#include "pose_refinement.hpp"

namespace mog::perception {

namespace {

using detail::Blob;
using detail::FramePoints;
using detail::Grid;
using detail::PixelClass;
using geom::Vec2;
using model::Vec3;

using Clock = std::chrono::steady_clock;
using model::seconds_since;

// rg chromaticity: invariant to the brightness of white light.
struct Chroma {
  double r = 1.0 / 3.0;
  double g = 1.0 / 3.0;
};
Chroma chroma_of(double r, double g, double b) {
  const double s = r + g + b;
  if (s <= 0.0) return {};
  return {r / s, g / s};
}
double distance(const Chroma& a, const Chroma& b) { return std::hypot(a.r - b.r, a.g - b.g); }

// Coarse search cell: twice the grid's (m); band of the footprint templates (m).
constexpr double kCoarseFactor = 2.0;
constexpr double kBand = 0.0015;
constexpr double kRingWeight = 1.0;
// A hole pixel's point comes from the object pixels within this many pixels.
constexpr int kFillWindow = 2;
constexpr std::size_t kFillSide = 5;  // the window's side, pixels
static_assert(kFillSide == 2 * kFillWindow + 1);

// the index of row v, column u of a row-major image `width` wide.
std::size_t pixel_index(int v, int u, int width) {
  return static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u);
}
// Dark pixels: below this share of the mean brightness of the object pixels in a window
// of this many pixels around them.
constexpr double kDarkShare = 0.8;
constexpr int kDarkWindow = 9;
// Unknown grid cells take the label of a known cell this near (cells).
constexpr double kGridFillCells = 2.0;

std::string num(double v) { return format_number(v); }

}  // namespace

struct Perceiver::Impl {
  model::CameraModel camera;
  model::ObjectLibrary library;
  PerceptionOptions options;
  FrameSources sources;
  std::vector<double> ray_x, ray_y;  // undistorted normalised image coordinates per pixel
  std::vector<ShapeType> types;
  std::unique_ptr<detail::FootprintTemplates> templates;

  // one classification of colours: the distinct colours of the types
  static std::vector<model::Rgb> colours_of(std::span<const ShapeType> ts) {
    std::vector<model::Rgb> out;
    for (const ShapeType& t : ts) {
      if (std::find(out.begin(), out.end(), t.color) == out.end()) out.push_back(t.color);
    }
    return out;
  }

  [[nodiscard]] PerceptionResult run(const model::RgbdFrame& frame, const model::Scene* expected) const;
};

namespace {

// The test of a footprint's share inside the camera's view (its top face's points).
class CameraView final : public detail::ViewTest {
 public:
  CameraView(const model::CameraModel& cam, const model::Transform3& table_from_camera)
      : cam_(cam), camera_from_table_(model::inverse_rigid(table_from_camera)) {}

  [[nodiscard]] bool in_view(const Vec3& p_T) const {
    const Vec3 p = model::transform_point(camera_from_table_, p_T);
    if (p.z <= 1e-3) return false;
    const auto uv = model::project(cam_, p);
    return uv[0] >= -0.5 && uv[1] >= -0.5 && uv[0] < cam_.width - 0.5 && uv[1] < cam_.height - 0.5;
  }
  [[nodiscard]] std::array<double, 2> pixel(const Vec3& p_T) const {
    return model::project(cam_, model::transform_point(camera_from_table_, p_T));
  }

  [[nodiscard]] double visible_share(const ShapeType& t, const geom::Pose2& X_WT) const override {
    const double step = t.radius_m / 5.0;
    std::size_t in = 0, all = 0;
    for (int i = -5; i <= 5; ++i) {
      for (int j = -5; j <= 5; ++j) {
        const Vec2 q{i * step, j * step};
        if (!geom::contains(t.footprint.vertices(), q)) continue;
        const Vec2 w = X_WT.apply(q);
        ++all;
        if (in_view({w.x, w.y, t.height_m})) ++in;
      }
    }
    return all > 0 ? static_cast<double>(in) / static_cast<double>(all) : 0.0;
  }

 private:
  model::CameraModel cam_;
  model::Transform3 camera_from_table_;
};

void check_frame(const model::RgbdFrame& f, const model::CameraModel& cam, const FrameSources& src) {
  model::validate_camera(f.camera, src.camera);
  const std::size_t n = f.pixels();
  if (f.color.size() != 3 * n) {
    throw InputError(src.color, "size",
                     "has " + std::to_string(f.color.size() / 3) + " pixels, the camera's " + std::to_string(f.camera.width) +
                         " x " + std::to_string(f.camera.height) + " needs " + std::to_string(n));
  }
  if (f.depth.size() != n) {
    throw InputError(src.depth, "size",
                     "has " + std::to_string(f.depth.size()) + " pixels, the camera's " + std::to_string(f.camera.width) +
                         " x " + std::to_string(f.camera.height) + " needs " + std::to_string(n));
  }
  if (f.camera.width != cam.width || f.camera.height != cam.height) {
    throw InputError(src.camera, "width", "is " + std::to_string(f.camera.width) + " x " + std::to_string(f.camera.height) +
                                              ", the perceiver's camera is " + std::to_string(cam.width) + " x " +
                                              std::to_string(cam.height));
  }
  if (f.camera.K != cam.K) throw InputError(src.camera, "K", "differs from the perceiver's camera");
  if (f.camera.D != cam.D) throw InputError(src.camera, "D", "differs from the perceiver's camera");
  if (f.camera.depth_scale != cam.depth_scale) {
    throw InputError(src.camera, "depth_scale", "is " + num(f.camera.depth_scale) + ", the perceiver's camera has " +
                                                    num(cam.depth_scale));
  }
  if (std::none_of(f.depth.begin(), f.depth.end(), [](std::uint16_t d) { return d != 0; })) {
    throw InputError(src.depth, "pixels", "has no depth reading: every pixel is 0");
  }
}

// Fills unknown cells of `known_mask` (!= 0: known) from the nearest known cell within
// `max_cells`, calling copy(from_row, from_col, to_row, to_col).
template <typename Copy>
void fill_from_nearest(const cv::Mat& known_mask, double max_cells, Copy copy) {
  cv::Mat src(known_mask.size(), CV_8U);
  for (int r = 0; r < src.rows; ++r) {
    const auto* k = known_mask.ptr<std::uint8_t>(r);
    auto* s = src.ptr<std::uint8_t>(r);
    for (int c = 0; c < src.cols; ++c) s[c] = k[c] != 0 ? 0 : 255;
  }
  cv::Mat dist, labels;
  cv::distanceTransform(src, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  std::vector<cv::Point> where;
  for (int r = 0; r < src.rows; ++r) {
    const auto* s = src.ptr<std::uint8_t>(r);
    const auto* l = labels.ptr<std::int32_t>(r);
    for (int c = 0; c < src.cols; ++c) {
      if (s[c] != 0) continue;
      const auto id = static_cast<std::size_t>(l[c]);
      if (where.size() <= id) where.resize(id + 1, cv::Point(-1, -1));
      where[id] = cv::Point(c, r);
    }
  }
  for (int r = 0; r < src.rows; ++r) {
    const auto* s = src.ptr<std::uint8_t>(r);
    const auto* d = dist.ptr<float>(r);
    const auto* l = labels.ptr<std::int32_t>(r);
    for (int c = 0; c < src.cols; ++c) {
      if (s[c] == 0 || static_cast<double>(d[c]) > max_cells) continue;
      const auto id = static_cast<std::size_t>(l[c]);
      if (id >= where.size() || where[id].x < 0) continue;
      copy(where[id].y, where[id].x, r, c);
    }
  }
}

struct ColourModel {
  std::vector<Chroma> classes;
  Chroma table;
  double table_radius = 0.0;
  double object_radius = 0.0;

  [[nodiscard]] int classify(const std::uint8_t* rgb) const {
    const double s = static_cast<double>(rgb[0]) + static_cast<double>(rgb[1]) + static_cast<double>(rgb[2]);
    if (s < 40.0) return -1;
    const Chroma c = chroma_of(rgb[0], rgb[1], rgb[2]);
    int best = -1;
    double bd = object_radius;
    for (std::size_t k = 0; k < classes.size(); ++k) {
      const double d = distance(c, classes[k]);
      if (d < bd) {
        bd = d;
        best = static_cast<int>(k);
      }
    }
    return best;
  }
  [[nodiscard]] bool table_like(const std::uint8_t* rgb) const {
    const Chroma c = chroma_of(rgb[0], rgb[1], rgb[2]);
    const double dt = distance(c, table);
    if (dt > table_radius) return false;
    for (const Chroma& k : classes) {
      if (distance(c, k) < dt) return false;
    }
    return true;
  }
};

}  // namespace

Perceiver::Perceiver(const model::CameraModel& camera, const model::ObjectLibrary& library,
                     const PerceptionOptions& options, const FrameSources& sources)
    : impl_(std::make_unique<Impl>()) {
  model::validate_camera(camera, sources.camera);
  if (library.size() == 0) throw InputError("library", "objects", "has no shapes");
  if (!(options.cell_size_m >= 0.0002 && options.cell_size_m <= 0.005)) {
    throw InputError("options", "cell_size_m", "must be within 0.0002..0.005 m, got " + num(options.cell_size_m));
  }
  Impl& m = *impl_;
  m.camera = camera;
  m.library = library;
  m.options = options;
  m.sources = sources;
  const std::size_t n = static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  m.ray_x.resize(n);
  m.ray_y.resize(n);
  if (camera.distorted()) {
    std::vector<cv::Point2f> px(n), und;
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        px[pixel_index(v, u, camera.width)] = cv::Point2f(static_cast<float>(u), static_cast<float>(v));
      }
    }
    const cv::Matx33d K(camera.K.data());
    const cv::Mat D(1, 5, CV_64F, const_cast<double*>(camera.D.data()));
    cv::undistortPoints(px, und, K, D, cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-9));
    for (std::size_t i = 0; i < n; ++i) {
      m.ray_x[i] = static_cast<double>(und[i].x);
      m.ray_y[i] = static_cast<double>(und[i].y);
    }
  } else {
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const std::size_t i = pixel_index(v, u, camera.width);
        m.ray_x[i] = (u - camera.cx()) / camera.fx();
        m.ray_y[i] = (v - camera.cy()) / camera.fy();
      }
    }
  }
  m.types = shape_types(library.shapes());
  m.templates = std::make_unique<detail::FootprintTemplates>(m.types, kCoarseFactor * options.cell_size_m, kBand,
                                                             options.search_angle_step_rad, kRingWeight);
}

Perceiver::~Perceiver() = default;
Perceiver::Perceiver(Perceiver&&) noexcept = default;
Perceiver& Perceiver::operator=(Perceiver&&) noexcept = default;

const PerceptionOptions& Perceiver::options() const { return impl_->options; }

PerceptionResult Perceiver::perceive(const model::RgbdFrame& frame, const model::Scene* expected) const {
  return impl_->run(frame, expected);
}

PerceptionResult perceive(const model::RgbdFrame& frame, const model::ObjectLibrary& library,
                          const PerceptionOptions& options, const model::Scene* expected, const FrameSources& sources) {
  model::validate_camera(frame.camera, sources.camera);
  return Perceiver(frame.camera, library, options, sources).perceive(frame, expected);
}

PerceptionResult Perceiver::Impl::run(const model::RgbdFrame& frame, const model::Scene* expected) const {
  const Clock::time_point t_start = Clock::now();
  check_frame(frame, camera, sources);
  const PerceptionOptions& opt = options;
  const int W = camera.width;
  const int H = camera.height;
  const std::size_t n = frame.pixels();
  const double k_noise = opt.depth_noise_per_m2;

  // --- the types sought: the library's, plus expected shapes the library lacks
  std::vector<ShapeType> all_types = types;
  const detail::FootprintTemplates* tmpl = templates.get();
  std::unique_ptr<detail::FootprintTemplates> extra_templates;
  std::vector<std::size_t> expected_type;  // per expected object
  if (expected != nullptr) {
    const std::size_t library_types = all_types.size();
    for (const model::SceneObject& o : expected->objects()) {
      std::size_t t = o.shape().name.empty() ? all_types.size() : find_type(all_types, o.shape().name);
      if (t == all_types.size()) t = add_to_types(all_types, o.shape());
      expected_type.push_back(t);
    }
    const bool extra = all_types.size() > library_types;
    if (extra) {
      extra_templates = std::make_unique<detail::FootprintTemplates>(
          all_types, kCoarseFactor * opt.cell_size_m, kBand, opt.search_angle_step_rad, kRingWeight);
      tmpl = extra_templates.get();
    }
  }
  ColourModel colours;
  const std::vector<model::Rgb> class_rgb = colours_of(all_types);
  for (const model::Rgb c : class_rgb) colours.classes.push_back(chroma_of(c.r, c.g, c.b));
  colours.object_radius = opt.object_color_distance;
  std::vector<int> type_colour(all_types.size());
  for (std::size_t t = 0; t < all_types.size(); ++t) {
    type_colour[t] = static_cast<int>(std::find(class_rgb.begin(), class_rgb.end(), all_types[t].color) - class_rgb.begin());
  }

  // --- the plane, from a sample of the valid depth
  std::vector<PlanePoint> samples;
  std::vector<std::size_t> sample_pixel;
  const int stride = std::max(1, opt.plane.stride);
  for (int v = stride / 2; v < H; v += stride) {
    for (int u = stride / 2; u < W; u += stride) {
      const std::size_t i = pixel_index(v, u, W);
      if (frame.depth[i] == 0) continue;
      const double z = frame.depth[i] * camera.depth_scale;
      const Vec3 p_C{ray_x[i] * z, ray_y[i] * z, z};
      samples.push_back({model::transform_point(frame.camera.table_from_camera, p_C), z});
      sample_pixel.push_back(i);
    }
  }
  Perception out;
  out.plane = fit_table_plane(samples, frame.camera, opt.plane, k_noise);
  if (out.plane.inliers == 0) {
    throw InputError(sources.depth, "pixels",
                     "shows no table plane within " + num(opt.plane.max_offset_m) + " m and " +
                         num(opt.plane.max_tilt_rad * 180.0 / 3.141592653589793) +
                         " degrees of the camera's nominal table (" + std::to_string(samples.size()) +
                         " sampled readings)");
  }
  const model::Transform3& X = out.plane.table_from_camera;
  const Vec3 origin = model::transform_point(X, {0.0, 0.0, 0.0});
  auto band = [&](double z) { return std::max(opt.plane.inlier_distance_m, 3.0 * k_noise * z * z); };

  // --- every pixel's point, class and colour
  FramePoints fp;
  fp.width = W;
  fp.height = H;
  fp.x.assign(n, 0.0);
  fp.y.assign(n, 0.0);
  fp.h.assign(n, 0.0);
  fp.cls.assign(n, PixelClass::none);
  fp.color.assign(n, -1);
  fp.filled.assign(n, 0);
  std::vector<Chroma> table_chromas;
  for (std::size_t i = 0; i < n; ++i) {
    if (frame.depth[i] == 0) continue;
    const double z = frame.depth[i] * camera.depth_scale;
    const Vec3 p = model::transform_point(X, {ray_x[i] * z, ray_y[i] * z, z});
    fp.x[i] = p.x;
    fp.y[i] = p.y;
    fp.h[i] = p.z;
    if (std::abs(p.z) <= band(z)) {
      fp.cls[i] = PixelClass::table;
      if (i % 7 == 0) {
        const std::uint8_t* c = &frame.color[3 * i];
        table_chromas.push_back(chroma_of(c[0], c[1], c[2]));
      }
    } else if (p.z >= opt.min_object_height_m) {
      fp.cls[i] = PixelClass::object;
    } else if (p.z > 0.0) {
      fp.cls[i] = PixelClass::between;
    }
  }
  // the table's colour from its inliers: the median chromaticity and its spread
  if (!table_chromas.empty()) {
    std::vector<double> rs, gs;
    for (const Chroma& c : table_chromas) {
      rs.push_back(c.r);
      gs.push_back(c.g);
    }
    std::nth_element(rs.begin(), rs.begin() + static_cast<std::ptrdiff_t>(rs.size() / 2), rs.end());
    std::nth_element(gs.begin(), gs.begin() + static_cast<std::ptrdiff_t>(gs.size() / 2), gs.end());
    colours.table = {rs[rs.size() / 2], gs[gs.size() / 2]};
    std::vector<double> ds;
    ds.reserve(table_chromas.size());
    for (const Chroma& c : table_chromas) ds.push_back(distance(c, colours.table));
    const std::size_t q = ds.size() * 9 / 10;
    std::nth_element(ds.begin(), ds.begin() + static_cast<std::ptrdiff_t>(q), ds.end());
    colours.table_radius = opt.table_color_distance + ds[q];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (fp.cls[i] == PixelClass::object) fp.color[i] = static_cast<std::int8_t>(colours.classify(&frame.color[3 * i]));
  }
  // holes: table-coloured ones on the table; object-coloured ones near object pixels of
  // that colour at their median height
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = pixel_index(v, u, W);
      if (frame.depth[i] != 0) continue;
      const std::uint8_t* c = &frame.color[3 * i];
      const Vec3 d = model::rotate_vector(X, {ray_x[i], ray_y[i], 1.0});
      if (d.z >= -1e-6) continue;
      double hh = 0.0;
      int cls = -1;
      if (colours.table_like(c)) {
        hh = 0.0;
      } else {
        cls = colours.classify(c);
        if (cls < 0) continue;
        std::array<double, kFillSide * kFillSide> hs{};
        std::size_t count = 0;
        for (int dv = -kFillWindow; dv <= kFillWindow; ++dv) {
          for (int du = -kFillWindow; du <= kFillWindow; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu < 0 || vv < 0 || uu >= W || vv >= H) continue;
            const std::size_t j = pixel_index(vv, uu, W);
            if (fp.cls[j] == PixelClass::object && fp.filled[j] == 0 && fp.color[j] == cls) hs[count++] = fp.h[j];
          }
        }
        if (count == 0) continue;
        // only a hole inside a top (its neighbours all at one height) is filled, at their
        // median height; at a depth edge (a wall, a gap, the top's outline) the height of
        // the hole is unknown, and a guess would move its point sideways along its ray
        // by millimetres
        const auto [lo, hi] = std::minmax_element(hs.begin(), hs.begin() + static_cast<std::ptrdiff_t>(count));
        const double z_here = origin.z - *hi;
        if (*hi - *lo > std::max(0.003, 3.0 * k_noise * z_here * z_here)) continue;
        std::nth_element(hs.begin(), hs.begin() + static_cast<std::ptrdiff_t>(count / 2),
                         hs.begin() + static_cast<std::ptrdiff_t>(count));
        hh = hs[count / 2];
      }
      const double t = (hh - origin.z) / d.z;
      fp.x[i] = origin.x + t * d.x;
      fp.y[i] = origin.y + t * d.y;
      fp.h[i] = hh;
      fp.cls[i] = cls < 0 ? PixelClass::table : PixelClass::object;
      fp.color[i] = static_cast<std::int8_t>(cls);
      fp.filled[i] = 1;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (fp.cls[i] == PixelClass::object && fp.filled[i] == 0) ++fp.objects;
  }
  // dark object pixels: below kDarkShare of the mean brightness of the object pixels of
  // their colour around them (tops are flat and lit alike; a gap or a wall is not)
  fp.dark.assign(n, 0);
  if (fp.objects > 0) {
    cv::Mat bright(H, W, CV_32F, cv::Scalar(0.0)), mask(H, W, CV_32F, cv::Scalar(0.0));
    for (std::size_t i = 0; i < n; ++i) {
      if (fp.cls[i] != PixelClass::object) continue;
      const std::uint8_t* c = &frame.color[3 * i];
      reinterpret_cast<float*>(bright.data)[i] = static_cast<float>(c[0] + c[1] + c[2]);
      reinterpret_cast<float*>(mask.data)[i] = 1.0f;
    }
    cv::Mat sum_b, sum_m;
    cv::boxFilter(bright, sum_b, CV_32F, cv::Size(kDarkWindow, kDarkWindow), cv::Point(-1, -1), false);
    cv::boxFilter(mask, sum_m, CV_32F, cv::Size(kDarkWindow, kDarkWindow), cv::Point(-1, -1), false);
    for (std::size_t i = 0; i < n; ++i) {
      if (fp.cls[i] != PixelClass::object) continue;
      const float m = reinterpret_cast<const float*>(sum_m.data)[i];
      const float mean = reinterpret_cast<const float*>(sum_b.data)[i] / std::max(1.0f, m);
      if (reinterpret_cast<const float*>(bright.data)[i] < static_cast<float>(kDarkShare) * mean) fp.dark[i] = 1;
    }
  }
  PerceptionTimings timings;
  timings.points_s = seconds_since(t_start);
  const Clock::time_point t_grid = Clock::now();

  const CameraView view(camera, X);
  std::vector<detail::Placement> chosen;
  Grid g;
  std::vector<Blob> blobs;
  std::vector<std::uint32_t> cell_start, cell_index;

  // --- the top-down grid over what stands above the plane
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (std::size_t i = 0; i < n; ++i) {
    if (fp.cls[i] != PixelClass::object) continue;
    min_x = std::min(min_x, fp.x[i]);
    max_x = std::max(max_x, fp.x[i]);
    min_y = std::min(min_y, fp.y[i]);
    max_y = std::max(max_y, fp.y[i]);
  }
  double max_radius = 0.0;
  for (const ShapeType& t : all_types) max_radius = std::max(max_radius, t.radius_m);
  const bool any_foreground = fp.objects > 0;
  if (any_foreground) {
    const double margin = max_radius + 0.02;
    min_x = std::max(min_x - margin, -3.0);
    min_y = std::max(min_y - margin, -3.0);
    max_x = std::min(max_x + margin, 3.0);
    max_y = std::min(max_y + margin, 3.0);
    g.cell = opt.cell_size_m;
    g.x0 = min_x;
    g.y0 = min_y;
    g.cols = std::max(1, static_cast<int>(std::ceil((max_x - min_x) / g.cell)));
    g.rows = std::max(1, static_cast<int>(std::ceil((max_y - min_y) / g.cell)));
    cv::Mat n_obj(g.rows, g.cols, CV_32S, cv::Scalar(0)), n_tab(g.rows, g.cols, CV_32S, cv::Scalar(0));
    cv::Mat n_real(g.rows, g.cols, CV_32S, cv::Scalar(0));
    cv::Mat sum_h(g.rows, g.cols, CV_32F, cv::Scalar(0.0)), max_h(g.rows, g.cols, CV_32F, cv::Scalar(-1.0));
    g.color = cv::Mat(g.rows, g.cols, CV_8S, cv::Scalar(-1));
    // cell -> points index (counting sort)
    const auto cells = static_cast<std::size_t>(g.rows) * static_cast<std::size_t>(g.cols);
    cell_start.assign(cells + 1, 0);
    std::vector<std::int32_t> cell_of_pixel(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
      if (fp.cls[i] != PixelClass::object && fp.cls[i] != PixelClass::table) continue;
      int c = 0, r = 0;
      if (!g.cell_of(fp.x[i], fp.y[i], c, r)) continue;
      cell_of_pixel[i] = r * g.cols + c;
      ++cell_start[static_cast<std::size_t>(cell_of_pixel[i]) + 1];
      if (fp.cls[i] == PixelClass::object) {
        ++n_obj.at<std::int32_t>(r, c);
        // filled holes count as occupied but do not set the cell's height (below: a cell
        // of filled holes only is an edge, lower than any top)
        if (fp.filled[i] == 0) {
          ++n_real.at<std::int32_t>(r, c);
          sum_h.at<float>(r, c) += static_cast<float>(fp.h[i]);
        }
        if (fp.h[i] > static_cast<double>(max_h.at<float>(r, c))) {
          max_h.at<float>(r, c) = static_cast<float>(fp.h[i]);
          g.color.at<std::int8_t>(r, c) = fp.color[i];
        }
      } else {
        ++n_tab.at<std::int32_t>(r, c);
      }
    }
    for (std::size_t k = 0; k < cells; ++k) cell_start[k + 1] += cell_start[k];
    cell_index.assign(cell_start[cells], 0);
    {
      std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
      for (std::size_t i = 0; i < n; ++i) {
        if (cell_of_pixel[i] < 0) continue;
        cell_index[fill[static_cast<std::size_t>(cell_of_pixel[i])]++] = static_cast<std::uint32_t>(i);
      }
    }
    g.edge = cv::Mat(g.rows, g.cols, CV_8U, cv::Scalar(0));
    for (std::size_t i = 0; i < n; ++i) {
      if (cell_of_pixel[i] < 0 || fp.dark[i] == 0 || fp.cls[i] != PixelClass::object) continue;
      g.edge.data[cell_of_pixel[i]] = 1;
    }
    g.label = cv::Mat(g.rows, g.cols, CV_8U, cv::Scalar(detail::kUnknown));
    g.height = cv::Mat(g.rows, g.cols, CV_32F, cv::Scalar(0.0));
    for (int r = 0; r < g.rows; ++r) {
      for (int c = 0; c < g.cols; ++c) {
        const int no = n_obj.at<std::int32_t>(r, c);
        const int nt = n_tab.at<std::int32_t>(r, c);
        if (no > 0 && no >= nt) {
          g.label.at<std::uint8_t>(r, c) = detail::kObject;
          const int nr = n_real.at<std::int32_t>(r, c);
          g.height.at<float>(r, c) = nr > 0 ? sum_h.at<float>(r, c) / static_cast<float>(nr)
                                            : static_cast<float>(opt.min_object_height_m);
        } else if (nt > 0) {
          g.label.at<std::uint8_t>(r, c) = detail::kTable;
        }
      }
    }
    // sampling gaps: unknown cells take the nearest known cell's label
    const cv::Mat known = g.label.clone();
    fill_from_nearest(known, kGridFillCells, [&](int fr, int fc, int tr, int tc) {
      g.label.at<std::uint8_t>(tr, tc) = g.label.at<std::uint8_t>(fr, fc);
      g.height.at<float>(tr, tc) = g.height.at<float>(fr, fc);
      g.color.at<std::int8_t>(tr, tc) = g.color.at<std::int8_t>(fr, fc);
    });
    // object cells without a colour take the nearest coloured object cell's
    cv::Mat coloured(g.rows, g.cols, CV_8U, cv::Scalar(0));
    bool any_uncoloured = false;
    for (int r = 0; r < g.rows; ++r) {
      for (int c = 0; c < g.cols; ++c) {
        if (g.label.at<std::uint8_t>(r, c) != detail::kObject) continue;
        if (g.color.at<std::int8_t>(r, c) >= 0) {
          coloured.at<std::uint8_t>(r, c) = 1;
        } else {
          any_uncoloured = true;
        }
      }
    }
    if (any_uncoloured) {
      const cv::Mat colour_before = g.color.clone();
      fill_from_nearest(coloured, 4.0, [&](int fr, int fc, int tr, int tc) {
        if (g.label.at<std::uint8_t>(tr, tc) == detail::kObject) g.color.at<std::int8_t>(tr, tc) = colour_before.at<std::int8_t>(fr, fc);
      });
    }
    // blobs: connected object cells of one colour
    g.blob = cv::Mat(g.rows, g.cols, CV_32S, cv::Scalar(0));
    for (std::size_t k = 0; k < class_rgb.size(); ++k) {
      double min_area = std::numeric_limits<double>::infinity();
      for (std::size_t t = 0; t < all_types.size(); ++t) {
        if (type_colour[t] == static_cast<int>(k)) min_area = std::min(min_area, all_types[t].footprint.area());
      }
      cv::Mat mask(g.rows, g.cols, CV_8U, cv::Scalar(0));
      for (int r = 0; r < g.rows; ++r) {
        for (int c = 0; c < g.cols; ++c) {
          if (g.label.at<std::uint8_t>(r, c) == detail::kObject && g.color.at<std::int8_t>(r, c) == static_cast<int>(k)) {
            mask.at<std::uint8_t>(r, c) = 1;
          }
        }
      }
      cv::Mat lab, stats, cents;
      const int count = cv::connectedComponentsWithStats(mask, lab, stats, cents, 8, CV_32S);
      for (int l = 1; l < count; ++l) {
        const int area = stats.at<std::int32_t>(l, cv::CC_STAT_AREA);
        if (static_cast<double>(area) * g.cell * g.cell < 0.15 * min_area) continue;
        Blob b;
        b.color = static_cast<int>(k);
        b.box = cv::Rect(stats.at<std::int32_t>(l, cv::CC_STAT_LEFT), stats.at<std::int32_t>(l, cv::CC_STAT_TOP),
                         stats.at<std::int32_t>(l, cv::CC_STAT_WIDTH), stats.at<std::int32_t>(l, cv::CC_STAT_HEIGHT));
        b.cells = static_cast<std::size_t>(area);
        std::vector<float> hs;
        const int id = static_cast<int>(blobs.size()) + 1;
        for (int r = b.box.y; r < b.box.y + b.box.height; ++r) {
          for (int c = b.box.x; c < b.box.x + b.box.width; ++c) {
            if (lab.at<std::int32_t>(r, c) != l) continue;
            g.blob.at<std::int32_t>(r, c) = id;
            hs.push_back(g.height.at<float>(r, c));
          }
        }
        std::nth_element(hs.begin(), hs.begin() + static_cast<std::ptrdiff_t>(hs.size() / 2), hs.end());
        b.top_height_m = static_cast<double>(hs[hs.size() / 2]);
        blobs.push_back(b);
      }
    }
  }
  timings.grid_s = seconds_since(t_grid);
  const Clock::time_point t_search = Clock::now();

  // --- the footprint search: expected types and counts first, then the whole library
  const double height_tol = std::max(0.003, 2.5 * k_noise * origin.z * origin.z);
  std::vector<detail::Placement> pool;
  for (std::size_t b = 0; b < blobs.size(); ++b) {
    std::vector<std::size_t> ids;
    for (std::size_t t = 0; t < all_types.size(); ++t) {
      if (type_colour[t] == blobs[b].color) ids.push_back(t);
    }
    std::vector<detail::Placement> found = detail::search_blob(g, blobs, b, all_types, ids, *tmpl, height_tol);
    pool.insert(pool.end(), found.begin(), found.end());
  }
  const std::size_t unlimited = std::numeric_limits<std::size_t>::max();
  if (expected != nullptr) {
    std::vector<std::size_t> remaining(all_types.size(), 0);
    for (const std::size_t t : expected_type) ++remaining[t];
    std::vector<detail::Placement> first;
    for (const detail::Placement& p : pool) {
      if (remaining[p.type] > 0) first.push_back(p);
    }
    detail::choose_placements(first, all_types, *tmpl, view, remaining, true, chosen);
  }
  {
    std::vector<std::size_t> remaining(all_types.size(), unlimited);
    detail::choose_placements(pool, all_types, *tmpl, view, remaining, expected == nullptr, chosen);
  }
  timings.identification_s = seconds_since(t_search);
  const Clock::time_point t_refine = Clock::now();

  // --- refinement, blob by blob, against the points
  std::vector<detail::RefineObject> refined(chosen.size());
  for (std::size_t i = 0; i < chosen.size(); ++i) refined[i] = {&all_types[chosen[i].type], chosen[i].pose};
  const detail::RefineOptions ropt{.height_tolerance_m = height_tol};
  for (std::size_t b = 0; b < blobs.size(); ++b) {
    std::vector<std::size_t> members;
    double reach = 0.0;
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      if (chosen[i].blob != b) continue;
      members.push_back(i);
      reach = std::max(reach, all_types[chosen[i].type].radius_m);
    }
    if (members.empty()) continue;
    const int pad = static_cast<int>(std::ceil((0.008) / g.cell));
    const cv::Rect region = cv::Rect(blobs[b].box.x - pad, blobs[b].box.y - pad, blobs[b].box.width + 2 * pad,
                                     blobs[b].box.height + 2 * pad) &
                            cv::Rect(0, 0, g.cols, g.rows);
    std::vector<detail::RefinePoint> pts;
    for (int r = region.y; r < region.y + region.height; ++r) {
      for (int c = region.x; c < region.x + region.width; ++c) {
        const std::size_t cell = pixel_index(r, c, g.cols);
        const int bl = g.blob.at<std::int32_t>(r, c);
        for (std::uint32_t k = cell_start[cell]; k < cell_start[cell + 1]; ++k) {
          const std::uint32_t i = cell_index[k];
          detail::RefinePoint p{fp.x[i], fp.y[i], fp.h[i], detail::PointKind::free};
          if (fp.cls[i] == PixelClass::object && (bl == static_cast<int>(b) + 1 || bl == 0)) {
            p.kind = fp.dark[i] != 0 ? detail::PointKind::edge : detail::PointKind::object;
          }
          pts.push_back(p);
        }
      }
    }
    std::vector<detail::RefineObject> objs;
    objs.reserve(members.size());
    for (const std::size_t i : members) objs.push_back(refined[i]);
    std::vector<geom::ConvexPolygon> others;
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      if (chosen[i].blob == b) continue;
      others.push_back(refined[i].type->footprint.transformed(refined[i].pose));
    }
    detail::refine_poses(pts, objs, others, ropt);
    // rival types: pentagons and hexagons of the same colour and height and a similar
    // size (the pink pentagon and hexagon, the two red hexagons), which the coarse search
    // tells apart less surely than the fit on the points does
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::size_t t = chosen[members[k]].type;
      std::vector<geom::ConvexPolygon> blockers = others;
      for (std::size_t j = 0; j < objs.size(); ++j) {
        if (j != k) blockers.push_back(objs[j].type->footprint.transformed(objs[j].pose));
      }
      double best_cost = -1.0;
      for (std::size_t rival = 0; rival < all_types.size(); ++rival) {
        const ShapeType& rt = all_types[rival];
        const double ratio = rt.footprint.area() / all_types[t].footprint.area();
        if (rival == t || type_colour[rival] != type_colour[t] || std::abs(rt.height_m - all_types[t].height_m) > height_tol ||
            ratio < 0.75 || ratio > 1.33 || rt.footprint.size() < 5 || all_types[t].footprint.size() < 5) {
          continue;
        }
        if (expected != nullptr && chosen[members[k]].expected) {
          // the expected counts hold: the rival must have an expected copy left
          const auto wanted = std::count(expected_type.begin(), expected_type.end(), rival);
          const auto taken = std::count_if(chosen.begin(), chosen.end(), [&](const detail::Placement& c) {
            return c.expected && c.type == rival;
          });
          if (taken >= wanted) continue;
        }
        const double rival_reach = std::max(rt.radius_m, all_types[t].radius_m) + 0.006;
        if (best_cost < 0.0) best_cost = detail::fit_cost(pts, all_types[t], objs[k].pose, blockers, rival_reach, ropt);
        const int starts = std::max(1, static_cast<int>(std::lround(rt.period_rad() / 0.2)));
        for (int st = 0; st < starts; ++st) {
          std::vector<detail::RefineObject> alt{
              {&rt, {objs[k].pose.x, objs[k].pose.y, objs[k].pose.theta + st * rt.period_rad() / starts}}};
          detail::refine_poses(pts, alt, blockers, ropt);
          const double c = detail::fit_cost(pts, rt, alt[0].pose, blockers, rival_reach, ropt);
          if (c < 0.8 * best_cost) {
            best_cost = c;
            objs[k] = alt[0];
            chosen[members[k]].type = rival;
          }
        }
      }
    }
    for (std::size_t k = 0; k < members.size(); ++k) refined[members[k]] = objs[k];
  }

  // --- sigmas, confidence, evidence per object
  struct Found {
    std::size_t type;
    geom::Pose2 pose;  // X_WT
    model::PoseSigma sigma;
    double confidence;
    ObjectEvidence evidence;
    bool expected;
  };
  std::vector<Found> found;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const detail::RefineObject& r = refined[i];
    const ShapeType& t = all_types[chosen[i].type];
    Found f{chosen[i].type, {r.pose.x, r.pose.y, model::wrap_angle(r.pose.theta)}, {}, 0.0, {}, chosen[i].expected};
    const double kxy = opt.sigma_xy_scale * opt.sigma_xy_scale;
    const double kth = opt.sigma_theta_scale * opt.sigma_theta_scale;
    f.sigma.xy_m = std::min(model::kMaxPoseSigmaXy,
                            std::sqrt(opt.min_sigma_xy_m * opt.min_sigma_xy_m + kxy * std::max(r.var_x, r.var_y)));
    f.sigma.theta_rad = std::min(model::kMaxPoseSigmaTheta, std::sqrt(opt.min_sigma_theta_rad * opt.min_sigma_theta_rad +
                                                                     kth * r.var_theta));
    f.evidence.visible_share = view.visible_share(t, f.pose);
    // support: the footprint's known cells that are occupied
    const geom::ConvexPolygon poly = t.footprint.transformed(f.pose);
    std::size_t occ = 0, known_cells = 0;
    const int rr = static_cast<int>(std::ceil(t.radius_m / g.cell)) + 1;
    int cc0 = 0, rc0 = 0;
    (void)g.cell_of(f.pose.x, f.pose.y, cc0, rc0);
    for (int gr = rc0 - rr; gr <= rc0 + rr; ++gr) {
      for (int gc = cc0 - rr; gc <= cc0 + rr; ++gc) {
        if (gr < 0 || gc < 0 || gr >= g.rows || gc >= g.cols) continue;
        if (!geom::contains(poly.vertices(), g.centre(gc, gr))) continue;
        const std::uint8_t l = g.label.at<std::uint8_t>(gr, gc);
        if (l == detail::kUnknown) continue;
        ++known_cells;
        if (l == detail::kObject) ++occ;
      }
    }
    f.evidence.support = known_cells > 0 ? static_cast<double>(occ) / static_cast<double>(known_cells) : 0.0;
    f.evidence.boundary_rms_m = r.boundary_rms_m;
    f.evidence.measured_height_m = r.measured_height_m;
    for (const model::ObjectShape& m : t.members) f.evidence.candidates.push_back(m.name);
    f.confidence = std::clamp(f.evidence.support, 0.0, 1.0) * (0.5 + 0.5 * f.evidence.visible_share);
    found.push_back(std::move(f));
  }

  // --- ids: the expected objects' by an optimal assignment within each type, else the
  // shape names in order of position
  std::vector<std::string> ids(found.size());
  std::vector<std::size_t> member(found.size(), 0);
  std::set<std::string> taken;
  if (expected != nullptr) {
    std::vector<char> matched(expected->size(), 0);
    for (std::size_t t = 0; t < all_types.size(); ++t) {
      std::vector<std::size_t> fi, ei;
      for (std::size_t i = 0; i < found.size(); ++i) {
        if (found[i].type == t && found[i].expected) fi.push_back(i);
      }
      for (std::size_t e = 0; e < expected->size(); ++e) {
        if (expected_type[e] == t) ei.push_back(e);
      }
      if (fi.empty() || ei.empty()) continue;
      std::vector<std::vector<double>> cost(fi.size(), std::vector<double>(ei.size()));
      for (std::size_t a = 0; a < fi.size(); ++a) {
        for (std::size_t b = 0; b < ei.size(); ++b) {
          const geom::ConvexPolygon fe = expected->object(ei[b]).footprint();
          cost[a][b] = geom::norm(found[fi[a]].pose.position() - fe.centroid());
        }
      }
      const std::vector<std::size_t> col = detail::assign_rows(cost);
      for (std::size_t a = 0; a < fi.size(); ++a) {
        const std::size_t e = ei[col[a]];
        ids[fi[a]] = expected->object(e).id();
        matched[e] = 1;
        const model::ObjectShape& s = expected->object(e).shape();
        for (std::size_t k = 0; k < all_types[t].members.size(); ++k) {
          if (all_types[t].members[k].name == s.name && all_types[t].members[k].footprint == s.footprint) member[fi[a]] = k;
        }
        taken.insert(ids[fi[a]]);
      }
    }
    for (std::size_t e = 0; e < expected->size(); ++e) {
      if (!matched[e]) out.missing.push_back(expected->object(e).id());
    }
  }
  {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < found.size(); ++i) {
      if (ids[i].empty()) order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (found[a].type != found[b].type) return found[a].type < found[b].type;
      if (found[a].pose.x != found[b].pose.x) return found[a].pose.x < found[b].pose.x;
      return found[a].pose.y < found[b].pose.y;
    });
    std::vector<std::size_t> used(all_types.size(), 0);
    for (const std::size_t i : order) {
      const ShapeType& t = all_types[found[i].type];
      for (;;) {
        const std::size_t k = used[found[i].type]++;
        member[i] = k % t.members.size();
        std::string id = t.members[member[i]].name;
        if (k >= t.members.size()) id.append("-").append(std::to_string(k / t.members.size() + 1));
        if (taken.insert(id).second) {
          ids[i] = id;
          break;
        }
      }
      if (expected != nullptr) out.unexpected.push_back(ids[i]);
    }
  }

  // --- the scene: separate what overlaps within the tolerance; drop the less confident of
  // a pair beyond it
  std::vector<char> keep(found.size(), 1);
  std::vector<geom::ConvexPolygon> polys;
  model::PoseSigma worst;
  for (std::size_t i = 0; i < found.size(); ++i) {
    const ShapeType& t = all_types[found[i].type];
    const geom::Pose2 X_WS = t.member_pose(member[i], found[i].pose);
    polys.push_back(t.members[member[i]].footprint.transformed(X_WS));
    worst.xy_m = std::max(worst.xy_m, found[i].sigma.xy_m);
    worst.theta_rad = std::max(worst.theta_rad, found[i].sigma.theta_rad);
  }
  model::ObservationOptions oo;
  oo.overlap_tolerance_m = std::min(model::kMaxOverlapTolerance, model::overlap_tolerance_for(worst));
  for (std::size_t i = 0; i < found.size(); ++i) {
    for (std::size_t j = i + 1; j < found.size(); ++j) {
      if (!keep[i] || !keep[j]) continue;
      if (geom::minimum_translation(polys[i].vertices(), polys[j].vertices()).depth_m > oo.overlap_tolerance_m) {
        keep[found[i].confidence >= found[j].confidence ? j : i] = 0;
      }
    }
  }
  std::vector<model::SceneObject> objects;
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (!keep[i]) continue;
    const ShapeType& t = all_types[found[i].type];
    model::SceneObject o(ids[i], t.members[member[i]], t.member_pose(member[i], found[i].pose));
    o.set_observation(found[i].sigma, found[i].confidence);
    objects.push_back(std::move(o));
    kept.push_back(i);
  }
  const model::Gripper gripper = expected != nullptr ? expected->gripper() : model::Gripper{};
  out.scene = model::resolve_observation(std::move(objects), gripper, oo).scene;
  for (const std::size_t i : kept) {
    found[i].evidence.id = ids[i];
    out.evidence.push_back(found[i].evidence);
  }
  if (expected != nullptr) {
    // dropped ones are not in the scene: they are missing, or no longer unexpected
    for (std::size_t i = 0; i < found.size(); ++i) {
      if (keep[i]) continue;
      const auto u = std::find(out.unexpected.begin(), out.unexpected.end(), ids[i]);
      if (u != out.unexpected.end()) {
        out.unexpected.erase(u);
      } else {
        out.missing.push_back(ids[i]);
      }
    }
  }

  // --- unexplained pixels
  out.unexplained.foreground_total = fp.objects;
  if (any_foreground) {
    cv::Mat covered(g.rows, g.cols, CV_8U, cv::Scalar(0));
    for (const model::SceneObject& o : out.scene.objects()) {
      std::vector<cv::Point> pts;
      for (const Vec2 v : o.footprint().vertices()) {
        pts.emplace_back(static_cast<int>(std::lround((v.x - g.x0) / g.cell - 0.5)),
                         static_cast<int>(std::lround((v.y - g.y0) / g.cell - 0.5)));
      }
      cv::fillConvexPoly(covered, pts, cv::Scalar(1));
    }
    cv::dilate(covered, covered, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
    for (std::size_t i = 0; i < n; ++i) {
      if (fp.cls[i] != PixelClass::object || fp.filled[i] != 0) continue;
      int c = 0, r = 0;
      if (!g.cell_of(fp.x[i], fp.y[i], c, r) || covered.at<std::uint8_t>(r, c) == 0) ++out.unexplained.foreground;
    }
  }
  if (out.scene.size() > 0) {
    cv::Mat tops(H, W, CV_8U, cv::Scalar(0));
    for (const model::SceneObject& o : out.scene.objects()) {
      std::vector<cv::Point> pts;
      bool ok = true;
      for (const Vec2 v : o.footprint().vertices()) {
        const Vec3 p_C = model::transform_point(model::inverse_rigid(X), {v.x, v.y, o.shape().height_m});
        if (p_C.z <= 1e-3) ok = false;
        const auto uv = model::project(camera, p_C);
        pts.emplace_back(static_cast<int>(std::lround(uv[0])), static_cast<int>(std::lround(uv[1])));
      }
      if (ok) cv::fillConvexPoly(tops, pts, cv::Scalar(1));
    }
    // the outline itself is shared with the table's edge pixels: erode by one pixel
    cv::erode(tops, tops, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    for (std::size_t i = 0; i < n; ++i) {
      if (tops.data[i] != 0 && fp.cls[i] == PixelClass::table && fp.filled[i] == 0) ++out.unexplained.unsupported;
    }
  }
  out.unexplained.share = static_cast<double>(out.unexplained.foreground + out.unexplained.unsupported) /
                          static_cast<double>(std::max<std::size_t>(1, out.unexplained.foreground_total));
  timings.refinement_s = seconds_since(t_refine);
  timings.total_s = seconds_since(t_start);
  return {std::move(out), timings};
}

}  // namespace mog::perception
