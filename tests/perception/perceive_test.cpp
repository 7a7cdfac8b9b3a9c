#include "mog/perception/perceive.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "mog/experiments/perception_metrics.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "mog/io/library_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/perception/shape_types.hpp"
#include "synthetic_frames.hpp"

namespace mog::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const model::ObjectLibrary& lib() { return io::builtin_library(); }

model::SceneObject at(const std::string& shape, double x, double y, double theta, const std::string& id = {}) {
  return {id.empty() ? shape : id, *lib().find(shape), {x, y, theta}};
}

testing::SyntheticOptions noisy(std::uint64_t seed = 1) {
  testing::SyntheticOptions o;
  o.noise = true;
  o.seed = seed;
  return o;
}

// The estimate of the true object `t`: the one whose footprint overlaps it most.
const model::SceneObject* estimate_of(const model::Scene& est, const model::SceneObject& t) {
  const model::SceneObject* best = nullptr;
  double best_ov = 0.5 * t.footprint().area();
  for (const model::SceneObject& e : est.objects()) {
    const double ov = geom::intersection_area(t.footprint().vertices(), e.footprint().vertices());
    if (ov > best_ov) {
      best_ov = ov;
      best = &e;
    }
  }
  return best;
}

// Every true object found as its own type, its footprint within `tol` (Hausdorff).
void expect_all_found(const model::Scene& truth, const Perception& p, double tol, const std::string& what) {
  EXPECT_EQ(p.scene.size(), truth.size()) << what;
  for (const model::SceneObject& t : truth.objects()) {
    const model::SceneObject* e = estimate_of(p.scene, t);
    ASSERT_NE(e, nullptr) << what << ": " << t.id() << " not found";
    EXPECT_TRUE(model::same_type(e->shape(), t.shape())) << what << ": " << t.id() << " taken for " << e->shape().name;
    EXPECT_LT(experiments::hausdorff_distance(e->footprint(), t.footprint()), tol) << what << ": " << t.id();
    ASSERT_TRUE(e->pose_sigma().has_value());
    ASSERT_TRUE(e->confidence().has_value());
    EXPECT_GT(*e->confidence(), 0.5) << what << ": " << t.id();
  }
}

TEST(Perceive, EveryLibraryShapeAloneIsIdentifiedAndPosed) {
  // six shapes per frame, 12 cm apart (alone: nothing touches), two poses each
  const auto shapes = lib().shapes();
  const model::CameraModel cam = model::overhead_camera(0.85);
  for (int pose = 0; pose < 2; ++pose) {
    for (std::size_t first = 0; first < shapes.size(); first += 6) {
      std::vector<model::SceneObject> objs;
      for (std::size_t k = first; k < std::min(first + 6, shapes.size()); ++k) {
        const double x = -0.15 + 0.12 * static_cast<double>((k - first) % 3);
        const double y = (k - first) < 3 ? -0.07 : 0.07;
        const double theta = 0.37 * static_cast<double>(k) + 1.9 * pose;
        objs.push_back(at(shapes[k].name, x + 0.01 * pose, y - 0.005 * pose, theta));
      }
      const model::Scene truth = model::Scene::make(objs);
      const Perception p = perceive(testing::render_synthetic(truth, cam, noisy(first + 100 * static_cast<std::size_t>(pose))), lib()).perception;
      expect_all_found(truth, p, 0.002, "shapes from " + shapes[first].name + ", pose " + std::to_string(pose));
    }
  }
}

TEST(Perceive, TouchingSameColouredNeighboursAreSplit) {
  // gr_1 and gr_2 side by side 0.2 mm apart; a row of five red bars 1 mm apart (the
  // protocol's rows, sec. 7.2)
  const double c = std::cos(0.4), s = std::sin(0.4);
  std::vector<model::SceneObject> objs{at("gr_1", -0.1, 0.05, 0.4), at("gr_2", -0.1 - 0.0072 * s, 0.05 + 0.0072 * c, 0.4)};
  for (int i = 0; i < 5; ++i) {
    objs.push_back(at("r_" + std::to_string(i + 1), 0.08 + 0.008 * i, -0.03, std::numbers::pi / 2));
  }
  const model::Scene truth = model::Scene::make(objs);
  const Perception p = perceive(testing::render_synthetic(truth, model::overhead_camera(0.85), noisy(3)), lib()).perception;
  expect_all_found(truth, p, 0.002, "touching neighbours");
  // copies get the names of their type's members
  for (const model::SceneObject& e : p.scene.objects()) {
    EXPECT_TRUE(e.id().rfind("gr_", 0) == 0 || e.id().rfind("r_", 0) == 0) << e.id();
  }
}

TEST(Perceive, ObjectsCutByTheImageBorderAreFoundWithLowerConfidence) {
  const model::CameraModel cam = model::overhead_camera(0.85);
  // the image's left edge meets the table at x = -0.85 * 320 / 570 = -0.477 m and the
  // top of a 30 mm object at -0.460 m: of the 36 mm bar's top, 21 mm are in view
  const double edge = -0.85 * 320.0 / 570.0;
  const model::Scene truth = model::Scene::make({at("rr_1", edge + 0.02, 0.0, 0.0), at("blue_quad", 0.05, 0.02, 0.5)});
  testing::SyntheticOptions o = noisy(5);
  o.table_size_x_m = 1.2;
  const Perception p = perceive(testing::render_synthetic(truth, cam, o), lib()).perception;
  ASSERT_EQ(p.scene.size(), 2u);
  const model::SceneObject* cut = estimate_of(p.scene, truth.object(0));
  const model::SceneObject* whole = estimate_of(p.scene, truth.object(1));
  ASSERT_NE(cut, nullptr);
  ASSERT_NE(whole, nullptr);
  EXPECT_LT(*cut->confidence(), *whole->confidence());
  // what is inside the view (its right end and long sides) places it: within its sigma
  const geom::Vec2 d = cut->footprint().centroid() - truth.object(0).footprint().centroid();
  EXPECT_LT(std::abs(d.y), 0.002);
  EXPECT_LT(std::abs(d.x), 3.0 * cut->pose_sigma()->xy_m + 0.001);
  const auto ev = std::find_if(p.evidence.begin(), p.evidence.end(), [&](const ObjectEvidence& e) { return e.id == cut->id(); });
  ASSERT_NE(ev, p.evidence.end());
  EXPECT_LT(ev->visible_share, 0.9);
}

struct Setting {
  std::string name;
  double height_m;
  double tilt_deg;
  double yaw_deg;
  model::Vec3 light;
  double ambient;
  model::Rgb table;
  bool distorted;
};

class PerceiveSetting : public ::testing::TestWithParam<Setting> {};

TEST_P(PerceiveSetting, ClusterOfTheTableIsFound) {
  const Setting& st = GetParam();
  // a cluster of the paper's table: different and same colours touching, 1 mm apart
  const model::Scene truth = model::Scene::make({
      at("red_triangle", -0.03, 0.0, 0.2), at("r_1", 0.0, 0.0, 1.2), at("rr_1", 0.03, 0.02, 2.0),
      at("gr_1", 0.06, -0.04, 0.3), at("gr_2", 0.058, -0.0315, 0.3), at("yellow_quad", -0.05, -0.05, 0.9),
      at("small_yellow_cube", -0.02, -0.06, 0.1), at("blue_pentagon", 0.1, 0.05, 0.4), at("pink_hex", -0.1, 0.06, 0.0),
      at("orange_triangle_like", 0.13, -0.02, 2.5)});
  model::CameraModel cam = model::tilted(model::overhead_camera(st.height_m), st.tilt_deg * kDeg, st.yaw_deg * kDeg);
  if (st.distorted) cam.D = {0.08, -0.15, 0.0005, -0.0008, 0.05};
  testing::SyntheticOptions o = noisy(11);
  o.light_direction = st.light;
  o.ambient = st.ambient;
  o.diffuse = 1.0 - st.ambient;
  o.table_color = st.table;
  const Perception p = perceive(testing::render_synthetic(truth, cam, o), lib()).perception;
  expect_all_found(truth, p, 0.0025, st.name);
}

INSTANTIATE_TEST_SUITE_P(
    CamerasAndLights, PerceiveSetting,
    ::testing::Values(Setting{"overhead", 0.85, 0.0, 0.0, {0.3, -0.25, 1.0}, 0.45, {200, 196, 188}, false},
                      Setting{"low", 0.75, 0.0, 0.0, {0.3, -0.25, 1.0}, 0.45, {200, 196, 188}, false},
                      Setting{"high", 0.95, 0.0, 0.0, {0.3, -0.25, 1.0}, 0.45, {200, 196, 188}, false},
                      Setting{"tilted", 0.85, 8.0, 0.0, {0.3, -0.25, 1.0}, 0.45, {200, 196, 188}, false},
                      Setting{"tilted_yawed", 0.9, 8.0, 35.0, {0.3, -0.25, 1.0}, 0.45, {200, 196, 188}, false},
                      Setting{"yawed", 0.85, 0.0, 90.0, {0.3, -0.25, 1.0}, 0.45, {200, 196, 188}, false},
                      Setting{"side_light", 0.85, 0.0, 0.0, {1.0, 0.3, 0.4}, 0.25, {200, 196, 188}, false},
                      Setting{"wood", 0.85, 0.0, 0.0, {0.3, -0.25, 1.0}, 0.45, {150, 111, 70}, false},
                      Setting{"dark", 0.85, 0.0, 0.0, {0.3, -0.25, 1.0}, 0.45, {60, 62, 66}, false},
                      Setting{"distorted", 0.85, 0.0, 0.0, {0.3, -0.25, 1.0}, 0.45, {200, 196, 188}, true}),
    [](const ::testing::TestParamInfo<Setting>& i) { return i.param.name; });

TEST(Perceive, EmptyTableGivesAnEmptyScene) {
  const model::Scene empty = model::Scene::make({});
  const PerceptionResult r = perceive(testing::render_synthetic(empty, model::overhead_camera(0.85), noisy()), lib());
  EXPECT_EQ(r.perception.scene.size(), 0u);
  EXPECT_EQ(r.perception.unexplained.foreground_total, 0u);
  EXPECT_GT(r.perception.plane.inliers, 0u);
}

TEST(Perceive, HostileFramesAreInputErrorsNamingTheSourceAndField) {
  const model::Scene truth = model::Scene::make({at("blue_quad", 0.0, 0.0, 0.0)});
  const model::RgbdFrame good = testing::render_synthetic(truth, model::overhead_camera(0.85));
  const FrameSources src{.color = "c.png", .depth = "d.png", .camera = "cam.json"};
  auto error_of = [&](const model::RgbdFrame& f) -> std::pair<std::string, std::string> {
    try {
      (void)perceive(f, lib(), {}, nullptr, src);
    } catch (const InputError& e) {
      return {e.source(), e.path()};
    }
    return {"", ""};
  };
  model::RgbdFrame f = good;
  f.color.resize(f.color.size() - 3);
  EXPECT_EQ(error_of(f), (std::pair<std::string, std::string>{"c.png", "size"}));
  f = good;
  f.depth.resize(100);
  EXPECT_EQ(error_of(f), (std::pair<std::string, std::string>{"d.png", "size"}));
  f = good;
  std::fill(f.depth.begin(), f.depth.end(), 0);
  EXPECT_EQ(error_of(f), (std::pair<std::string, std::string>{"d.png", "pixels"}));
  f = good;
  f.camera.K[0] = -1.0;
  EXPECT_EQ(error_of(f), (std::pair<std::string, std::string>{"cam.json", "K"}));
  // a frame of another camera than the perceiver's
  const Perceiver pc(model::overhead_camera(0.85), lib(), {}, src);
  f = good;
  f.camera.K[2] += 3.0;
  try {
    (void)pc.perceive(f);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "cam.json");
    EXPECT_EQ(e.path(), "K");
  }
}

TEST(Perceive, SameFrameSameResult) {
  const model::Scene truth = model::Scene::make({at("gr_1", 0.0, 0.0, 0.3),
                                                 at("gr_2", -0.0072 * std::sin(0.3), 0.0072 * std::cos(0.3), 0.3),
                                                 at("red_hex_small", 0.06, 0.02, 0.1)});
  const model::RgbdFrame f = testing::render_synthetic(truth, model::overhead_camera(0.85), noisy(9));
  const Perceiver pc(f.camera, lib());
  const Perception a = pc.perceive(f).perception;
  const Perception b = pc.perceive(f).perception;
  const Perception c = perceive(f, lib()).perception;
  for (const Perception* q : {&b, &c}) {
    ASSERT_EQ(a.scene.size(), q->scene.size());
    for (std::size_t i = 0; i < a.scene.size(); ++i) {
      EXPECT_EQ(a.scene.object(i).id(), q->scene.object(i).id());
      EXPECT_EQ(a.scene.object(i).pose(), q->scene.object(i).pose());
      EXPECT_EQ(a.scene.object(i).pose_sigma(), q->scene.object(i).pose_sigma());
      EXPECT_EQ(a.scene.object(i).confidence(), q->scene.object(i).confidence());
    }
    EXPECT_EQ(a.evidence, q->evidence);
    EXPECT_EQ(a.plane, q->plane);
    EXPECT_EQ(a.unexplained, q->unexplained);
  }
}

TEST(Perceive, ExpectedObjectsNameTheFoundOnesAndReportMissingAndUnexpected) {
  // on the table: gr_1 and gr_2 (swapped against the expectation), a blue quad; expected:
  // the two green bars and a red triangle (missing); the quad is unexpected
  const model::Scene table = model::Scene::make({at("gr_1", -0.05, 0.0, 0.0, "left"), at("gr_2", 0.05, 0.0, 0.0, "right"),
                                                 at("blue_quad", 0.0, 0.08, 0.3)});
  const model::Scene expected = model::Scene::make({at("gr_2", -0.052, 0.001, 0.02, "a"), at("gr_1", 0.049, 0.0, 0.0, "b"),
                                                    at("red_triangle", 0.1, -0.1, 0.0, "c")});
  const Perception p =
      perceive(testing::render_synthetic(table, model::overhead_camera(0.85), noisy(4)), lib(), {}, &expected).perception;
  ASSERT_EQ(p.scene.size(), 3u);
  const auto a = p.scene.find("a");
  const auto b = p.scene.find("b");
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_LT(p.scene.object(*a).pose().x, 0.0);
  EXPECT_GT(p.scene.object(*b).pose().x, 0.0);
  EXPECT_EQ(p.scene.object(*a).shape().name, "gr_2");
  EXPECT_EQ(p.missing, std::vector<std::string>{"c"});
  ASSERT_EQ(p.unexpected.size(), 1u);
  const auto u = p.scene.find(p.unexpected[0]);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(p.scene.object(*u).shape().name, "blue_quad");
}

TEST(Perceive, ForeignObjectsAreUnexplainedForeground) {
  // a purple box no library shape has the colour of, next to a known object
  model::ObjectShape box = *lib().find("blue_quad");
  box.name.clear();
  box.color = {142, 92, 199};
  const model::Scene truth = model::Scene::make({model::SceneObject("box", box, {0.05, 0.0, 0.0}), at("r_1", -0.05, 0.0, 0.0)});
  const Perception p = perceive(testing::render_synthetic(truth, model::overhead_camera(0.85), noisy(6)), lib()).perception;
  ASSERT_EQ(p.scene.size(), 1u);
  EXPECT_EQ(p.scene.object(0).shape().name, "r_1");
  EXPECT_GT(p.unexplained.foreground, 300u);
  EXPECT_GT(p.unexplained.share, 0.3);
  // the known one alone explains its own pixels
  const model::Scene alone = model::Scene::make({at("r_1", -0.05, 0.0, 0.0)});
  const Perception q = perceive(testing::render_synthetic(alone, model::overhead_camera(0.85), noisy(6)), lib()).perception;
  EXPECT_LT(q.unexplained.share, 0.05);
}

TEST(ShapeTypes, CopiesAreOneTypeWithTheirSymmetry) {
  const std::vector<ShapeType> types = shape_types(lib().shapes());
  const std::size_t gr = find_type(types, "gr_1");
  ASSERT_LT(gr, types.size());
  EXPECT_EQ(types[gr].members.size(), 4u);
  EXPECT_EQ(find_type(types, "gr_4"), gr);
  EXPECT_EQ(types[gr].symmetry, 2);
  EXPECT_EQ(types[find_type(types, "small_yellow_cube")].symmetry, 4);
  // within 0.2 mm of a regular hexagon: its yaw is seen modulo 60 degrees
  EXPECT_EQ(types[find_type(types, "pink_hex")].symmetry, 6);
  EXPECT_EQ(types[find_type(types, "yellow_quad")].symmetry, 2);  // a parallelogram
  EXPECT_EQ(types[find_type(types, "green_triangle_like")].symmetry, 1);
  EXPECT_NE(find_type(types, "pink_hex"), find_type(types, "red_hex_large"));  // colours differ
  // 34 shapes, 19 types: the 11 t1 shapes, four colours of t2 bars and four of t3
  EXPECT_EQ(types.size(), 19u);
}

}  // namespace
}  // namespace mog::perception
