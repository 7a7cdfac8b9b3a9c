// Perception on frames of the cell's camera (MuJoCo's renderer, physics::CameraRenderer)
// with its Astra-like noise, from more than one camera pose and lighting.

#include <cmath>
#include <numbers>
#include <optional>

#include <gtest/gtest.h>

#include "mog/experiments/perception_metrics.hpp"
#include "mog/io/library_json.hpp"
#include "mog/perception/perceive.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace mog::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

model::SceneObject at(const std::string& shape, double x, double y, double theta) {
  return {shape, *io::builtin_library().find(shape), {x, y, theta}};
}

// A renderer, or nullopt (the test is skipped) when this machine has no OpenGL context.
std::optional<physics::CameraRenderer> renderer(const std::string& lighting) {
  physics::CameraRenderOptions o;
  o.lighting = *physics::lighting_preset(lighting);
  try {
    return std::optional<physics::CameraRenderer>(std::in_place, o);
  } catch (const physics::RenderError& e) {
    if (e.failure() == physics::RenderFailure::no_gl_context) return std::nullopt;
    throw;
  }
}

struct Setting {
  std::string name;
  std::string lighting;
  double height_m;
  double tilt_deg;
  double yaw_deg;
};

class PerceiveRendered : public ::testing::TestWithParam<Setting> {};

TEST_P(PerceiveRendered, ClusterIsFoundAndPlaced) {
  const Setting& st = GetParam();
  std::optional<physics::CameraRenderer> r = renderer(st.lighting);
  if (!r) GTEST_SKIP() << "no OpenGL context";
  const model::Scene truth = model::Scene::make({
      at("red_triangle", -0.03, 0.0, 0.2), at("r_1", 0.0, 0.0, 1.2), at("rr_1", 0.03, 0.02, 2.0),
      at("gr_1", 0.06, -0.04, 0.3), at("gr_2", 0.058, -0.0315, 0.3), at("yellow_quad", -0.05, -0.05, 0.9),
      at("small_yellow_cube", -0.02, -0.06, 0.1), at("blue_pentagon", 0.1, 0.05, 0.4), at("pink_hex", -0.1, 0.06, 0.0),
      at("orange_triangle_like", 0.13, -0.02, 2.5), at("bl_1", -0.2, -0.1, 0.7), at("grp_1", 0.2, 0.1, -0.3)});
  const model::CameraModel cam =
      model::tilted(model::overhead_camera(st.height_m), st.tilt_deg * kDeg, st.yaw_deg * kDeg);
  const model::RgbdFrame frame = r->render(truth, cam, 7);
  const Perception p = perceive(frame, io::builtin_library()).perception;
  const experiments::SceneMatch m = experiments::match_scenes(truth, p.scene);
  EXPECT_TRUE(m.spurious.empty()) << st.name;
  for (const experiments::ObjectMatch& o : m.objects) {
    const std::string id = truth.object(o.truth).id();
    EXPECT_TRUE(o.identified) << st.name << ": " << id;
    if (!o.identified) continue;
    EXPECT_LT(o.hausdorff_m, 0.0025) << st.name << ": " << id;
    EXPECT_LT(o.centroid_error_m, 0.0015) << st.name << ": " << id;
  }
  EXPECT_LT(p.unexplained.share, 0.1) << st.name;
}

INSTANTIATE_TEST_SUITE_P(CamerasAndLights, PerceiveRendered,
                         ::testing::Values(Setting{"overhead", "overhead", 0.85, 0.0, 0.0},
                                           Setting{"window_tilted", "window", 0.9, 8.0, 30.0},
                                           Setting{"dim_high", "dim", 0.95, 0.0, 0.0},
                                           Setting{"flat_low", "flat", 0.75, 4.0, -60.0}),
                         [](const ::testing::TestParamInfo<Setting>& i) { return i.param.name; });

}  // namespace
}  // namespace mog::perception
