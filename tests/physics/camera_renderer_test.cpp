// The cell's camera against geometry: with the noise off, the table plane's pixels hold
// its depth along the optical axis and objects' tops appear where their footprints
// project, at their height and in their colour, for straight-down, tilted and yawed
// cameras, off-centre and non-square intrinsics and distortion. With the noise on, its
// statistics are the model's, and a seed gives one frame.

#include "mog/physics/camera_renderer.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::physics {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

model::SceneObject obj(const char* id, const char* shape_name, double x, double y, double yaw) {
  return {id, *io::builtin_library().find(shape_name), {x, y, yaw}};
}

// a few objects of different shapes and colours, apart.
model::Scene test_table() {
  return model::Scene::make({obj("cube", "small_yellow_cube", 0.08, 0.05, 0.3), obj("tri", "red_triangle", -0.1, -0.06, 1.1),
                             obj("pent", "blue_pentagon", 0.02, -0.1, -0.4), obj("quad", "green_triangle_like", -0.12, 0.1, 2.0)});
}

CameraRenderOptions noiseless() {
  CameraRenderOptions o;
  o.noise = false;
  return o;
}

// one renderer per test program: its context and compiled model are reused across tests.
CameraRenderer& shared_renderer() {
  static CameraRenderer r(noiseless());
  return r;
}

model::CameraModel off_centre(model::CameraModel c) {
  c.K[2] = 331.7;
  c.K[5] = 228.2;
  return c;
}

// the cameras of the tests: straight down, tilted 8 degrees and yawed, at 0.75 and 0.95 m,
// with off-centre, non-square and distorted intrinsics.
std::vector<std::pair<const char*, model::CameraModel>> cameras() {
  std::vector<std::pair<const char*, model::CameraModel>> out;
  out.emplace_back("down_0.85", model::overhead_camera());
  out.emplace_back("tilted_0.75_offcentre", off_centre(model::tilted(model::overhead_camera(0.75, 0.01, -0.02), 8 * kDeg, 30 * kDeg)));
  model::CameraModel far = off_centre(model::tilted(model::overhead_camera(0.95, -0.02, 0.01), -8 * kDeg, 100 * kDeg));
  far.K[4] = 561.0;  // non-square pixels: rendered as a pinhole and resampled
  out.emplace_back("tilted_0.95_nonsquare", far);
  model::CameraModel distorted = model::tilted(model::overhead_camera(0.85), 5 * kDeg, -60 * kDeg);
  distorted.D = {0.06, -0.12, 0.0008, -0.0004, 0.02};
  out.emplace_back("distorted", distorted);
  return out;
}

// where the ray of pixel (u, v) meets the table-frame plane z = z_T: the point in the
// camera frame (its z is the depth along the optical axis).
std::optional<model::Vec3> hit_plane(const model::CameraModel& c, double u, double v, double z_T) {
  const model::Vec3 ray_C = model::back_project(c, u, v, 1.0);
  const model::Vec3 o = model::transform_point(c.table_from_camera, {0, 0, 0});
  const model::Vec3 d = model::rotate_vector(c.table_from_camera, ray_C);
  if (std::abs(d.z) < 1e-9) return std::nullopt;
  const double t = (z_T - o.z) / d.z;
  if (t <= 0.0) return std::nullopt;
  return model::Vec3{ray_C.x * t, ray_C.y * t, ray_C.z * t};
}

double depth_m(const model::RgbdFrame& f, int u, int v) {
  return f.depth[static_cast<std::size_t>(v) * static_cast<std::size_t>(f.camera.width) + static_cast<std::size_t>(u)] *
         f.camera.depth_scale;
}

model::Rgb color_at(const model::RgbdFrame& f, int u, int v) {
  const std::size_t i = 3 * (static_cast<std::size_t>(v) * static_cast<std::size_t>(f.camera.width) + static_cast<std::size_t>(u));
  return {f.color[i], f.color[i + 1], f.color[i + 2]};
}

// the smallest distance from p to any object's footprint (m; 0 inside one).
double distance_to_objects(const model::Scene& s, geom::Vec2 p) {
  double best = 1e9;
  for (const model::SceneObject& o : s.objects()) {
    const auto v = o.footprint().vertices();
    bool inside = true;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const geom::Vec2 a = v[i];
      const geom::Vec2 b = v[(i + 1) % v.size()];
      if (geom::cross(b - a, p - a) < 0.0) inside = false;
      const double t = std::clamp(geom::dot(p - a, b - a) / geom::dot(b - a, b - a), 0.0, 1.0);
      best = std::min(best, geom::norm(p - (a + t * (b - a))));
    }
    if (inside) return 0.0;
  }
  return best;
}

// whether the ray of pixel (u, v) reaches the table plane at least 4 mm clear of every
// object (no object's top or side in the way, and not at an object's foot).
bool clear_view(const model::Scene& s, const model::CameraModel& c, int u, int v) {
  for (double z = 0.0; z <= 0.05; z += 0.0025) {
    const auto p_C = hit_plane(c, u, v, z);
    if (!p_C) return false;
    const model::Vec3 p_T = model::transform_point(c.table_from_camera, *p_C);
    if (distance_to_objects(s, {p_T.x, p_T.y}) < 0.004) return false;
  }
  return true;
}

TEST(CameraRenderer, TablePixelsHoldThePlanesDepthAlongTheOpticalAxis) {
  CameraRenderer& r = shared_renderer();
  const model::Scene table = test_table();
  const Rect t = CellLayout{}.table;
  for (const auto& [name, camera] : cameras()) {
    SCOPED_TRACE(name);
    const model::RgbdFrame f = r.render(table, camera, 0);
    ASSERT_TRUE(f.consistent());
    EXPECT_EQ(f.camera, camera);
    int checked = 0;
    for (int v = 10; v < camera.height; v += 23) {
      for (int u = 10; u < camera.width; u += 29) {
        const auto p_C = hit_plane(camera, u, v, 0.0);
        ASSERT_TRUE(p_C);
        const model::Vec3 p_T = model::transform_point(camera.table_from_camera, *p_C);
        // on the table, away from its edges and from the objects (and their edges).
        if (std::abs(p_T.x - t.center.x) > 0.5 * t.size_x_m - 0.01 || std::abs(p_T.y - t.center.y) > 0.5 * t.size_y_m - 0.01) continue;
        if (!clear_view(table, camera, u, v)) continue;
        // half a millimetre of quantisation, and a little more.
        EXPECT_NEAR(depth_m(f, u, v), p_C->z, 0.0006) << "pixel " << u << ", " << v;
        ++checked;
      }
    }
    EXPECT_GT(checked, 100);
  }
}

TEST(CameraRenderer, ObjectTopsAppearAtTheirProjectedFootprintsAtTheirHeightInTheirColour) {
  CameraRenderer& r = shared_renderer();
  const model::Scene table = test_table();
  for (const auto& [name, camera] : cameras()) {
    SCOPED_TRACE(name);
    const model::RgbdFrame f = r.render(table, camera, 0);
    const model::Transform3 camera_from_table = model::inverse_rigid(camera.table_from_camera);
    for (const model::SceneObject& o : table.objects()) {
      SCOPED_TRACE(o.id());
      const double h = o.shape().height_m;
      const auto v = o.footprint().vertices();
      geom::Vec2 c{0, 0};
      for (const geom::Vec2& p : v) c = c + (1.0 / static_cast<double>(v.size())) * p;
      for (const geom::Vec2& corner : v) {
        // inside the top, 35% of the way from the centre to a corner, and 1 cm outside
        // the footprint beyond that corner.
        for (const double s : {0.0, 0.35}) {
          const geom::Vec2 p = c + s * (corner - c);
          const auto uv = model::project(camera, model::transform_point(camera_from_table, {p.x, p.y, h}));
          const int u = static_cast<int>(std::lround(uv[0]));
          const int w = static_cast<int>(std::lround(uv[1]));
          const auto top = hit_plane(camera, u, w, h);
          ASSERT_TRUE(top);
          EXPECT_NEAR(depth_m(f, u, w), top->z, 0.0006);
          const model::Rgb got = color_at(f, u, w);
          const model::Rgb want = o.shape().color;
          // lit by ambient + key light at about 0.99 of full white, plus a faint highlight.
          EXPECT_NEAR(got.r, want.r, 16);
          EXPECT_NEAR(got.g, want.g, 16);
          EXPECT_NEAR(got.b, want.b, 16);
        }
        const geom::Vec2 out = corner + (0.01 / geom::norm(corner - c)) * (corner - c);
        const auto uv = model::project(camera, model::transform_point(camera_from_table, {out.x, out.y, 0.0}));
        const int u = static_cast<int>(std::lround(uv[0]));
        const int w = static_cast<int>(std::lround(uv[1]));
        if (clear_view(table, camera, u, w)) {
          const auto floor = hit_plane(camera, u, w, 0.0);
          EXPECT_NEAR(depth_m(f, u, w), floor->z, 0.0006) << "beside " << o.id();
        }
      }
    }
  }
}

TEST(CameraRenderer, BeyondTheTableTheFloorAndTheBinAreDeeper) {
  CameraRenderer& r = shared_renderer();
  const model::CameraModel camera = model::overhead_camera(1.2);
  const model::RgbdFrame f = r.render(test_table(), camera, 0);
  // the corner pixel sees the floor, 0.75 m below the table top.
  EXPECT_NEAR(depth_m(f, 2, 2), 1.2 + 0.75, 0.001);
  // the bin's floor, 0.1 m below the table top, at the bin's centre.
  const Rect bin = CellLayout{}.bin;
  const auto uv = model::project(camera, model::transform_point(model::inverse_rigid(camera.table_from_camera),
                                                                {bin.center.x, bin.center.y, -0.1}));
  EXPECT_NEAR(depth_m(f, static_cast<int>(std::lround(uv[0])), static_cast<int>(std::lround(uv[1]))), 1.3, 0.001);
}

TEST(CameraRenderer, ReusesItsModelForTheSameObjectsAndForFewerOfThem) {
  CameraRenderer r(noiseless());
  const model::Scene table = test_table();
  const model::CameraModel camera = model::overhead_camera();
  r.render(table, camera, 0);
  EXPECT_TRUE(r.last_stats().compiled);
  // the same objects moved: no compile.
  std::vector<model::SceneObject> moved;
  for (const model::SceneObject& o : table.objects()) moved.push_back(o.with_pose({o.pose().x + 0.01, o.pose().y, o.pose().theta}));
  r.render(model::Scene::make(moved), camera, 0);
  EXPECT_FALSE(r.last_stats().compiled);
  // the cube picked: no compile, and the table shows where it was.
  std::vector<model::SceneObject> rest(table.objects().begin() + 1, table.objects().end());
  const model::RgbdFrame f = r.render(model::Scene::make(rest), camera, 0);
  EXPECT_FALSE(r.last_stats().compiled);
  const auto uv = model::project(camera, model::transform_point(model::inverse_rigid(camera.table_from_camera), {0.08, 0.05, 0.0}));
  EXPECT_NEAR(depth_m(f, static_cast<int>(std::lround(uv[0])), static_cast<int>(std::lround(uv[1]))), 0.85, 0.0006);
  // a new object: compiled anew.
  rest.push_back(obj("new", "pink_hex", 0.2, 0.1, 0.0));
  r.render(model::Scene::make(rest), camera, 0);
  EXPECT_TRUE(r.last_stats().compiled);
}

TEST(CameraRenderer, ResamplesOnlyWhatAPinholeCannotRenderExactly) {
  CameraRenderer& r = shared_renderer();
  for (const auto& [name, camera] : cameras()) {
    r.render(test_table(), camera, 0);
    EXPECT_EQ(r.last_stats().resampled, camera.fx() != camera.fy() || camera.distorted()) << name;
  }
}

// statistics of the depth over a flat stretch of table: the mean and the spread of
// (measured - true) depth on pixels that have a reading.
struct Spread {
  double mean_m = 0.0;
  double sigma_m = 0.0;
  double missing = 0.0;  // fraction of the stretch without a reading
};

Spread table_spread(const model::RgbdFrame& f, double true_z) {
  double sum = 0.0;
  double sum2 = 0.0;
  int n = 0;
  int missing = 0;
  // the table's middle, where the test table has no object: x in [0.12, 0.3], y in [-0.2, 0.2]
  // for a camera straight above the origin.
  for (int v = 100; v < 380; ++v) {
    for (int u = 410; u < 520; ++u) {
      const double z = depth_m(f, u, v);
      if (z == 0.0) {
        ++missing;
        continue;
      }
      sum += z - true_z;
      sum2 += (z - true_z) * (z - true_z);
      ++n;
    }
  }
  const double mean = sum / n;
  return {mean, std::sqrt(sum2 / n - mean * mean), static_cast<double>(missing) / (n + missing)};
}

TEST(CameraRenderer, DepthNoiseGrowsWithTheSquareOfTheDepthAsTheModelSays) {
  CameraRenderOptions o;
  o.depth_noise.holes_per_frame = 0.0;
  o.depth_noise.edge_dropout_probability = 0.0;
  CameraRenderer r(o);
  for (const double height : {0.75, 0.85, 0.95}) {
    SCOPED_TRACE(height);
    const model::RgbdFrame f = r.render(test_table(), model::overhead_camera(height), 7);
    const Spread s = table_spread(f, height);
    // the normal error, and 1 mm steps (uniform: 1/12 mm^2 of variance).
    const double sigma = o.depth_noise.sigma_at_1m_m * height * height;
    EXPECT_NEAR(s.sigma_m, std::sqrt(sigma * sigma + 1e-6 / 12.0), 0.05 * sigma);
    EXPECT_NEAR(s.mean_m, 0.0, 0.0001);
    EXPECT_EQ(s.missing, 0.0);
  }
  // about 1 mm at 0.85 m.
  EXPECT_NEAR(o.depth_noise.sigma_at_1m_m * 0.85 * 0.85, 0.001, 0.00005);
}

TEST(CameraRenderer, ColourNoiseHasTheModelsSpread) {
  CameraRenderOptions o;
  CameraRenderer noisy(o);
  const model::CameraModel camera = model::overhead_camera();
  const model::RgbdFrame a = noisy.render(test_table(), camera, 3);
  const model::RgbdFrame clean = shared_renderer().render(test_table(), camera, 3);
  double sum2 = 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.color.size(); ++i) {
    const double d = static_cast<double>(a.color[i]) - static_cast<double>(clean.color[i]);
    sum += d;
    sum2 += d * d;
  }
  const double n = static_cast<double>(a.color.size());
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  // rounding adds 1/12 of a level squared; clipping at 0 and 255 takes a little off.
  EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), std::sqrt(4.0 + 1.0 / 12.0), 0.1);
}

TEST(CameraRenderer, TheProjectorLeavesAShadowBandOnTheFarSideOfEdges) {
  CameraRenderOptions o;
  o.depth_noise.holes_per_frame = 0.0;
  o.depth_noise.edge_dropout_probability = 0.0;
  o.depth_noise.sigma_at_1m_m = 0.0;
  o.color_noise.sigma_levels = 0.0;
  // a tall box, so the band is several pixels wide: f b (1/z_top - 1/z_table).
  model::ObjectShape tower = *io::builtin_library().find("small_yellow_cube");
  tower.height_m = 0.25;
  const model::Scene table = model::Scene::make({model::SceneObject("tower", tower, {0.0, 0.0, 0.0})});
  const model::CameraModel camera = model::overhead_camera();
  const model::RgbdFrame f = CameraRenderer(o).render(table, camera, 0);
  const double band_px = camera.fx() * o.depth_noise.baseline_m * (1.0 / 0.6 - 1.0 / 0.85);  // 17.5 px
  const int v = 240;
  // the tower's edges on the image row through its middle.
  int left = -1;
  int right = -1;
  for (int u = 0; u < camera.width; ++u) {
    if (std::abs(depth_m(f, u, v) - 0.6) < 0.001) {
      if (left < 0) left = u;
      right = u;
    }
  }
  ASSERT_GT(left, 0);
  // the projector is on the camera's +x side (image right): the band lies on the left.
  int missing_left = 0;
  for (int u = left - 1; u >= 0 && depth_m(f, u, v) == 0.0; --u) ++missing_left;
  EXPECT_NEAR(missing_left, band_px, 1.5);
  EXPECT_NEAR(depth_m(f, left - missing_left - 1, v), 0.85, 0.0006);
  EXPECT_NEAR(depth_m(f, right + 1, v), 0.85, 0.0006);
  // the colour camera sees the table there all the same.
  EXPECT_NEAR(color_at(f, left - 3, v).r, color_at(f, right + 40, v).r, 12);
}

TEST(CameraRenderer, NoisyFramesHaveEdgeDropoutsAndHolesButMostPixelsRead) {
  CameraRenderer r{CameraRenderOptions{}};
  const model::RgbdFrame f = r.render(test_table(), model::overhead_camera(), 11);
  std::size_t zeros = 0;
  for (const std::uint16_t d : f.depth) zeros += d == 0 ? 1u : 0u;
  const double fraction = static_cast<double>(zeros) / static_cast<double>(f.depth.size());
  // the table's left edge band (about 24 px over the floor), objects' edges, a few holes.
  EXPECT_GT(fraction, 0.01);
  EXPECT_LT(fraction, 0.10);
  // the edges of an object lose some of their pixels: around the cube's footprint.
  const model::CameraModel& c = f.camera;
  const model::Scene table = test_table();
  const model::SceneObject& cube = table.object(0);
  int dropped = 0;
  int edge = 0;
  const auto v = cube.footprint().vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (double t = 0.05; t < 1.0; t += 0.05) {
      const geom::Vec2 p = v[i] + t * (v[(i + 1) % v.size()] - v[i]);
      const auto uv = model::project(c, model::transform_point(model::inverse_rigid(c.table_from_camera), {p.x, p.y, 0.03}));
      ++edge;
      dropped += depth_m(f, static_cast<int>(std::lround(uv[0])), static_cast<int>(std::lround(uv[1]))) == 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(dropped, edge / 5);
  EXPECT_LT(dropped, edge);
}

TEST(CameraRenderer, TheSameSeedGivesTheSameFrameAndAnotherSeedOtherNoise) {
  CameraRenderer r{CameraRenderOptions{}};
  const model::CameraModel camera = model::tilted(model::overhead_camera(0.8), 8 * kDeg, 20 * kDeg);
  const model::RgbdFrame a = r.render(test_table(), camera, 42);
  const model::RgbdFrame b = r.render(test_table(), camera, 42);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.color, b.color);
  // a fresh renderer too.
  const model::RgbdFrame c = CameraRenderer{CameraRenderOptions{}}.render(test_table(), camera, 42);
  EXPECT_EQ(a.depth, c.depth);
  EXPECT_EQ(a.color, c.color);
  const model::RgbdFrame d = r.render(test_table(), camera, 43);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.depth.size(); ++i) differ += a.depth[i] != d.depth[i] ? 1u : 0u;
  EXPECT_GT(differ, a.depth.size() / 4);
  EXPECT_NE(a.color, d.color);
}

// the mean colour of a block of table pixels, away from the test table's objects.
model::Rgb table_patch(const model::RgbdFrame& f) {
  double s[3] = {0, 0, 0};
  int n = 0;
  for (int v = 150; v < 330; v += 3) {
    for (int u = 420; u < 510; u += 3) {
      const model::Rgb c = color_at(f, u, v);
      s[0] += c.r;
      s[1] += c.g;
      s[2] += c.b;
      ++n;
    }
  }
  return {static_cast<std::uint8_t>(s[0] / n), static_cast<std::uint8_t>(s[1] / n), static_cast<std::uint8_t>(s[2] / n)};
}

TEST(CameraRenderer, LightingPresetsAndTableColoursChangeTheImage) {
  ASSERT_EQ(lighting_preset_names().size(), 4u);
  const model::CameraModel camera = model::overhead_camera();
  std::vector<int> brightness;
  for (const std::string_view name : lighting_preset_names()) {
    CameraRenderOptions o = noiseless();
    o.lighting = *lighting_preset(name);
    const model::Rgb c = table_patch(CameraRenderer(o).render(test_table(), camera, 0));
    brightness.push_back(c.r + c.g + c.b);
  }
  EXPECT_FALSE(lighting_preset("candle"));
  // overhead and flat light the table almost fully; dim does not.
  const model::Rgb table = CameraRenderOptions{}.table_color;
  EXPECT_NEAR(brightness[0], table.r + table.g + table.b, 30);
  EXPECT_LT(brightness[2], brightness[0] * 0.6);
  EXPECT_NE(brightness[1], brightness[0]);
  CameraRenderOptions o = noiseless();
  o.table_color = {0x20, 0x30, 0xa0};
  const model::Rgb blue = table_patch(CameraRenderer(o).render(test_table(), camera, 0));
  EXPECT_NEAR(blue.r, 0x20, 6);
  EXPECT_NEAR(blue.g, 0x30, 6);
  EXPECT_NEAR(blue.b, 0xa0, 8);
}

TEST(CameraRenderer, RefusesBadCamerasAndOptions) {
  CameraRenderer& r = shared_renderer();
  model::CameraModel c = model::overhead_camera();
  c.K[0] = -1.0;
  try {
    r.render(test_table(), c, 0);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "camera");
    EXPECT_EQ(e.path(), "K");
  }
  c = model::overhead_camera();
  // barrel distortion so strong that the image's corners see no ray at all.
  c.D = {-3.0, 0.0, 0.0, 0.0, 0.0};
  try {
    r.render(test_table(), c, 0);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "D");
    EXPECT_THAT(e.message(), HasSubstr("no inverse"));
  }
  CameraRenderOptions o;
  o.lighting.key_direction = {0.0, 0.0, 1.0};
  EXPECT_THROW(CameraRenderer{o}, std::invalid_argument);
  o = CameraRenderOptions{};
  o.depth_noise.edge_dropout_probability = 2.0;
  EXPECT_THROW(CameraRenderer{o}, std::invalid_argument);
}

TEST(CameraRenderer, AProcessKeepsToTheBackendItBoundMuJoCoTo) {
  const GlBackend bound = shared_renderer().backend();
  ASSERT_NE(bound, GlBackend::automatic);
  CameraRenderOptions o = noiseless();
  o.backend = bound == GlBackend::egl ? GlBackend::osmesa : GlBackend::egl;
  try {
    CameraRenderer other(o);
    ADD_FAILURE() << "a second backend was made";
  } catch (const RenderError& e) {
    EXPECT_EQ(e.failure(), RenderFailure::no_gl_context);
    EXPECT_THAT(e.what(), HasSubstr("one backend per process"));
  }
  o.backend = bound;
  EXPECT_EQ(CameraRenderer(o).backend(), bound);
  EXPECT_THAT(shared_renderer().gl_renderer(), ::testing::Not(::testing::IsEmpty()));
}

// each backend in a fresh process (a death test re-runs the program): it renders the
// table plane at its depth.
void render_with(GlBackend backend) {
  CameraRenderOptions o = noiseless();
  o.backend = backend;
  CameraRenderer r(o);
  if (r.backend() != backend) std::_Exit(3);
  const model::RgbdFrame f = r.render(test_table(), model::overhead_camera(), 0);
  std::_Exit(std::abs(depth_m(f, 500, 240) - 0.85) < 0.0006 ? 0 : 4);
}

TEST(CameraRendererBackends, EglAndOsmesaEachRenderInAFreshProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(render_with(GlBackend::egl), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(render_with(GlBackend::osmesa), ::testing::ExitedWithCode(0), "");
}

TEST(CameraRendererBackends, NoWorkingOpenGlIsAnErrorThatSaysSoNotACrash) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        // EGL without a vendor library, and OSMesa refused: nothing can make a context.
        setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json", 1);
        CameraRenderOptions o = noiseless();
        o.backend = GlBackend::egl;
        try {
          CameraRenderer r(o);
        } catch (const RenderError& e) {
          std::fprintf(stderr, "%s\n", e.what());
          std::_Exit(e.failure() == RenderFailure::no_gl_context ? 7 : 8);
        }
        std::_Exit(9);
      },
      ::testing::ExitedWithCode(7), "no OpenGL context for the camera \\(EGL: ");
}

TEST(CameraRendererBackends, AnUnknownMogGlValueIsBadInput) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("MOG_GL", "vulkan", 1);
        try {
          CameraRenderer r{CameraRenderOptions{}};
        } catch (const InputError& e) {
          std::fprintf(stderr, "%s\n", e.what());
          std::_Exit(5);
        }
        std::_Exit(6);
      },
      ::testing::ExitedWithCode(5), "MOG_GL: must be egl, osmesa or auto, got \"vulkan\"");
}

}  // namespace
}  // namespace mog::physics
