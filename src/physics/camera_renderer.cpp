#include "mog/physics/camera_renderer.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <shared_mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "camera_image.hpp"
#include "camera_mjcf.hpp"
#include "gl_context.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/rng.hpp"
#include "mog/model/timing.hpp"
#include "mujoco_runtime.hpp"
#include "sensor_noise.hpp"

namespace mog::physics {

std::string_view to_string(GlBackend b) {
  switch (b) {
    case GlBackend::automatic: return "automatic";
    case GlBackend::egl: return "egl";
    case GlBackend::osmesa: return "osmesa";
  }
  return "automatic";
}

std::optional<GlBackend> parse_gl_backend(std::string_view t) {
  if (t == "auto" || t == "automatic") return GlBackend::automatic;
  if (t == "egl") return GlBackend::egl;
  if (t == "osmesa") return GlBackend::osmesa;
  return std::nullopt;
}

namespace {

constexpr std::array<std::string_view, 4> kLightingPresets{"overhead", "window", "dim", "flat"};

// the rendering camera's clip planes (m): nearer than any object can come to a camera
// above the table, farther than the floor seen at a slant. With a 24-bit depth buffer the
// depth's resolution at 1 m is 1 um.
constexpr double kNear = 0.05;
constexpr double kFar = 20.0;
// hidden objects of a reused model lie this far below the table (m): beyond the far plane.
constexpr double kHiddenZ = -100.0;

void check_unit(double v, const char* name) {
  if (!(v >= 0.0 && v <= 1.0)) throw std::invalid_argument(std::string("CameraRenderOptions: ") + name + " must lie in [0, 1]");
}

void validate_options(const CameraRenderOptions& o) {
  const Lighting& l = o.lighting;
  const model::Vec3& d = l.key_direction;
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || !(d.z < 0.0)) {
    throw std::invalid_argument("CameraRenderOptions: the key light must shine downwards (key_direction.z < 0)");
  }
  check_unit(l.key_intensity, "lighting.key_intensity");
  check_unit(l.ambient, "lighting.ambient");
  check_unit(l.specular, "lighting.specular");
  const DepthNoise& n = o.depth_noise;
  const bool depth_ok = n.sigma_at_1m_m >= 0.0 && n.sigma_at_1m_m <= 0.1 && std::abs(n.baseline_m) <= 1.0 && n.edge_jump_m > 0.0 &&
                        n.edge_dropout_probability >= 0.0 && n.edge_dropout_probability <= 1.0 && n.edge_band_px >= 0 &&
                        n.edge_band_px <= 16 && n.holes_per_frame >= 0.0 && n.holes_per_frame <= 1000.0 &&
                        n.max_hole_radius_px >= 1 && n.max_hole_radius_px <= 64 && n.min_range_m >= 0.0 &&
                        n.max_range_m > n.min_range_m;
  if (!depth_ok) throw std::invalid_argument("CameraRenderOptions: depth_noise out of range");
  if (!(o.color_noise.sigma_levels >= 0.0 && o.color_noise.sigma_levels <= 64.0)) {
    throw std::invalid_argument("CameraRenderOptions: color_noise.sigma_levels must lie in [0, 64]");
  }
  const auto rect_ok = [](const Rect& r) { return r.size_x_m > 0.0 && r.size_y_m > 0.0 && r.size_x_m < 10.0 && r.size_y_m < 10.0; };
  if (!rect_ok(o.layout.table) || !rect_ok(o.layout.bin) || !(o.table_height_m > 0.0 && o.table_height_m < 10.0) ||
      !(o.bin_depth_m > 0.0 && o.bin_depth_m < o.table_height_m)) {
    throw std::invalid_argument("CameraRenderOptions: the layout is out of range");
  }
}

bool same_look(const model::ObjectShape& a, const model::ObjectShape& b) {
  return a.footprint == b.footprint && a.height_m == b.height_m && a.color == b.color;
}

using model::seconds_since;

// MuJoCo's renderer errors (mju_error, made exceptions by install_handlers) as RenderError.
template <typename F>
void renderer_call(const char* what, F&& f) {
  try {
    f();
  } catch (const detail::MujocoError& e) {
    throw RenderError(RenderFailure::gl_error, std::string(what) + ": " + e.what());
  }
}

}  // namespace

std::optional<Lighting> lighting_preset(std::string_view name) {
  Lighting l;
  if (name == "overhead") return l;
  if (name == "window") {
    l.key_direction = {1.0, 0.35, -0.55};
    l.key_intensity = 0.75;
    l.ambient = 0.25;
    return l;
  }
  if (name == "dim") {
    l.key_direction = {0.2, 0.1, -1.0};
    l.key_intensity = 0.3;
    l.ambient = 0.2;
    l.specular = 0.02;
    return l;
  }
  if (name == "flat") {
    l.key_intensity = 0.0;
    l.ambient = 0.97;
    l.specular = 0.0;
    l.shadows = false;
    return l;
  }
  return std::nullopt;
}

std::span<const std::string_view> lighting_preset_names() { return kLightingPresets; }

struct CameraRenderer::Impl {
  CameraRenderOptions options;
  std::unique_ptr<detail::GlContext> gl;
  RenderStats stats;

  // the compiled visual model: its objects (ids and shapes) and MuJoCo's parts.
  std::vector<std::pair<std::string, model::ObjectShape>> objects;
  detail::ModelPtr model;
  detail::DataPtr data;
  std::vector<int> bodies;
  mjvScene scene{};
  bool scene_made = false;
  mjrContext context{};
  bool context_made = false;

  // the resampling of the last camera's intrinsics.
  std::optional<model::CameraModel> planned_for;
  detail::Resampling plan;

  explicit Impl(const CameraRenderOptions& o) : options(o) {}
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (!gl) return;
    try {
      const detail::CurrentContext current(*gl);
      drop_model();
    } catch (...) {
      // a context that cannot be made current any more: its resources go with it.
    }
  }

  // frees the compiled model and its GPU resources (GL current).
  void drop_model() {
    if (context_made) {
      mjr_freeContext(&context);
      context_made = false;
    }
    if (scene_made) {
      mjv_freeScene(&scene);
      scene_made = false;
    }
    data.reset();
    model.reset();
    objects.clear();
    bodies.clear();
  }

  // for each object of `table`, the compiled object that draws it; empty when the
  // compiled model cannot draw the table (then it is compiled anew).
  [[nodiscard]] std::vector<std::size_t> match(const model::Scene& table) const {
    if (!model) return {};
    std::vector<std::size_t> to(table.size());
    std::vector<bool> used(objects.size(), false);
    for (std::size_t i = 0; i < table.size(); ++i) {
      const model::SceneObject& o = table.object(i);
      std::size_t k = 0;
      while (k < objects.size() && (used[k] || objects[k].first != o.id() || !same_look(objects[k].second, o.shape()))) ++k;
      if (k == objects.size()) return {};
      used[k] = true;
      to[i] = k;
    }
    return to;
  }

  // compiles the visual model of `table` (GL current).
  void compile(const model::Scene& table) {
    drop_model();
    std::vector<model::ObjectShape> shapes;
    for (const model::SceneObject& o : table.objects()) {
      objects.emplace_back(o.id(), o.shape());
      shapes.push_back(o.shape());
    }
    std::string error;
    model = detail::load_model(detail::build_camera_mjcf(shapes, options), error);
    if (!model) throw RenderError(RenderFailure::gl_error, "MuJoCo could not compile the camera's model: " + error);
    data.reset(mj_makeData(model.get()));
    if (!data) throw RenderError(RenderFailure::gl_error, "MuJoCo could not allocate the camera's model data");
    for (std::size_t k = 0; k < objects.size(); ++k) {
      bodies.push_back(mj_name2id(model.get(), mjOBJ_BODY, detail::camera_object_body(k).c_str()));
    }
    mjv_defaultScene(&scene);
    renderer_call("mjv_makeScene", [&] { mjv_makeScene(model.get(), &scene, model->ngeom + 8); });
    scene_made = true;
  }

  // an offscreen buffer of at least width x height (GL current).
  void ensure_buffer(int width, int height) {
    if (context_made && context.offWidth >= width && context.offHeight >= height) return;
    model->vis.global.offwidth = std::max(width, context_made ? context.offWidth : 0);
    model->vis.global.offheight = std::max(height, context_made ? context.offHeight : 0);
    if (!context_made) mjr_defaultContext(&context);
    renderer_call("mjr_makeContext", [&] { mjr_makeContext(model.get(), &context, mjFONTSCALE_100); });
    context_made = true;
    if (context.offWidth < width || context.offHeight < height) {
      throw RenderError(RenderFailure::gl_error, "the OpenGL context has no " + std::to_string(width) + " x " +
                                                     std::to_string(height) + " offscreen buffer");
    }
    renderer_call("mjr_setBuffer", [&] { mjr_setBuffer(mjFB_OFFSCREEN, &context); });
  }

  // the table's objects at their poses, the others out of sight.
  void place(const model::Scene& table, const std::vector<std::size_t>& to) {
    for (const int b : bodies) model->body_pos[3 * b + 2] = kHiddenZ;
    for (std::size_t i = 0; i < table.size(); ++i) {
      const geom::Pose2& p = table.object(i).pose();
      const auto b = static_cast<std::ptrdiff_t>(bodies[to[i]]);
      model->body_pos[3 * b] = p.x;
      model->body_pos[3 * b + 1] = p.y;
      model->body_pos[3 * b + 2] = 0.0;
      model->body_quat[4 * b] = std::cos(0.5 * p.theta);
      model->body_quat[4 * b + 1] = 0.0;
      model->body_quat[4 * b + 2] = 0.0;
      model->body_quat[4 * b + 3] = std::sin(0.5 * p.theta);
    }
    mj_kinematics(model.get(), data.get());
    mj_camlight(model.get(), data.get());
  }

  // MuJoCo's image of `view` from the camera's pose (GL current, the engine lock held
  // shared): colour and metric depth.
  detail::MetricImage draw(const model::CameraModel& camera, const detail::PinholeView& view) {
    mjvOption option;
    mjv_defaultOption(&option);
    mjvPerturb perturb;
    mjv_defaultPerturb(&perturb);
    mjvCamera free_camera;
    mjv_defaultCamera(&free_camera);
    const int w = view.width;
    const int h = view.height;
    std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    std::vector<float> depth(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    {
      renderer_call("mjv_updateScene",
                    [&] { mjv_updateScene(model.get(), data.get(), &option, &perturb, &free_camera, mjCAT_ALL, &scene); });
      // the camera: OpenCV's axes (x right, y down, z forward) as OpenGL's eye (looking
      // along -z with y up), and the frustum whose pixel centres are the camera's.
      const model::Transform3& X = camera.table_from_camera;
      const auto n = static_cast<float>(kNear);
      for (mjvGLCamera& c : scene.camera) {
        for (int k = 0; k < 3; ++k) {
          const std::size_t row = 4 * static_cast<std::size_t>(k);
          c.pos[k] = static_cast<float>(X[row + 3]);
          c.forward[k] = static_cast<float>(X[row + 2]);
          c.up[k] = static_cast<float>(-X[row + 1]);
        }
        c.frustum_near = n;
        c.frustum_far = static_cast<float>(kFar);
        c.frustum_center = static_cast<float>(kNear * (0.5 * (w - 1) - view.cx) / view.f);
        c.frustum_top = static_cast<float>(kNear * (view.cy + 0.5) / view.f);
        c.frustum_bottom = static_cast<float>(kNear * (view.cy + 0.5 - h) / view.f);
      }
      scene.enabletransform = 0;
      scene.stereo = mjSTEREO_NONE;
      scene.flags[mjRND_SHADOW] = options.lighting.shadows ? 1 : 0;
      scene.flags[mjRND_SKYBOX] = 0;
      scene.flags[mjRND_FOG] = 0;
      scene.flags[mjRND_HAZE] = 0;
      scene.flags[mjRND_REFLECTION] = 0;
      scene.flags[mjRND_WIREFRAME] = 0;
      scene.flags[mjRND_SEGMENT] = 0;
      scene.flags[mjRND_IDCOLOR] = 0;
      const mjrRect viewport{0, 0, w, h};
      renderer_call("mjr_render", [&] {
        mjr_setBuffer(mjFB_OFFSCREEN, &context);
        mjr_render(viewport, &scene, &context);
        mjr_readPixels(rgb.data(), depth.data(), viewport, &context);
      });
      if (const int err = mjr_getError(); err != 0) {
        throw RenderError(RenderFailure::gl_error, "OpenGL error " + std::to_string(err) + " while rendering the camera's image");
      }
    }
    // OpenGL's rows run bottom-up; its depth is the depth buffer's non-linear value d in
    // [0, 1], whose eye depth along the optical axis is n f / (f - d (f - n)).
    detail::MetricImage im;
    im.width = w;
    im.height = h;
    im.rgb.resize(rgb.size());
    im.z_m.resize(depth.size());
    for (int j = 0; j < h; ++j) {
      const std::size_t from = static_cast<std::size_t>(j) * static_cast<std::size_t>(w);
      const std::size_t to = static_cast<std::size_t>(h - 1 - j) * static_cast<std::size_t>(w);
      std::copy_n(rgb.begin() + static_cast<std::ptrdiff_t>(3 * from), 3 * w, im.rgb.begin() + static_cast<std::ptrdiff_t>(3 * to));
      for (int u = 0; u < w; ++u) {
        const auto d = static_cast<double>(depth[from + static_cast<std::size_t>(u)]);
        im.z_m[to + static_cast<std::size_t>(u)] = d < 1.0 ? kNear * kFar / (kFar - d * (kFar - kNear)) : 0.0;
      }
    }
    return im;
  }
};

CameraRenderer::CameraRenderer(const CameraRenderOptions& options) : impl_(std::make_unique<Impl>(options)) {
  validate_options(impl_->options);
  detail::install_handlers();
  impl_->gl = detail::make_gl_context(impl_->options.backend);
}

CameraRenderer::~CameraRenderer() = default;

const CameraRenderOptions& CameraRenderer::options() const { return impl_->options; }
GlBackend CameraRenderer::backend() const { return impl_->gl->backend(); }
const std::string& CameraRenderer::gl_renderer() const { return impl_->gl->renderer(); }
const RenderStats& CameraRenderer::last_stats() const { return impl_->stats; }

model::RgbdFrame CameraRenderer::render(const model::Scene& table, const model::CameraModel& camera, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  model::validate_camera(camera, "camera");
  Impl& m = *impl_;
  m.stats = {};
  // the rendered view depends on the intrinsics only.
  const bool same_intrinsics = m.planned_for && m.planned_for->width == camera.width && m.planned_for->height == camera.height &&
                               m.planned_for->K == camera.K && m.planned_for->D == camera.D;
  if (!same_intrinsics) {
    m.plan = detail::plan_resampling(camera);
    m.planned_for = camera;
  }
  const detail::PinholeView& view = m.plan.view;
  detail::MetricImage image;
  {
    const detail::CurrentContext current(*m.gl);
    std::vector<std::size_t> to = m.match(table);
    if (to.size() != table.size() || !m.model) {
      m.compile(table);
      to.resize(table.size());
      for (std::size_t i = 0; i < to.size(); ++i) to[i] = i;
      m.stats.compiled = true;
    }
    // as simulations do: no compile swaps MuJoCo's error handlers meanwhile.
    const std::shared_lock<std::shared_mutex> lock(detail::engine_mutex());
    m.ensure_buffer(view.width, view.height);
    m.place(table, to);
    const auto drawing = std::chrono::steady_clock::now();
    image = m.draw(camera, view);
    m.stats.render_s = seconds_since(drawing);
  }
  model::Rng rng(seed);
  const CameraRenderOptions& o = m.options;
  if (o.noise) {
    detail::drop_projector_shadows(image, view, o.depth_noise.baseline_m);
    detail::drop_edges(image, o.depth_noise, rng);
  }
  if (!m.plan.direct) image = detail::resample(image, m.plan, camera.width, camera.height);
  if (o.noise) {
    detail::add_depth_noise(image, o.depth_noise, rng);
    detail::add_color_noise(image, o.color_noise, rng);
  }
  model::RgbdFrame frame;
  frame.camera = camera;
  frame.color = std::move(image.rgb);
  frame.depth = detail::quantise_depth(image.z_m, camera.depth_scale);
  m.stats.resampled = !m.plan.direct;
  m.stats.render_width = view.width;
  m.stats.render_height = view.height;
  m.stats.total_s = seconds_since(start);
  return frame;
}

}  // namespace mog::physics
