// The picking cell's camera in the loop: an RGB-D frame of the true table, rendered and
// perceived, and whole picking runs planned on such frames.

#include "mog/pick/cell_observer.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "mog/experiments/paper_table.hpp"
#include "mog/geom/vec2.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/pick_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/physics/picking_cell.hpp"
#include "mog/pick/picking.hpp"

namespace mog::pick {
namespace {

model::Scene small_table(std::uint64_t seed) {
  experiments::PaperTableOptions t;
  t.objects = 6;
  return experiments::paper_table(io::builtin_library(), seed, t);
}

CameraOptions rgbd_camera() {
  CameraOptions c;
  c.kind = CameraKind::rgbd;
  return c;
}

TEST(CellObserver, SeesTheTrueTableThroughItsFrames) {
  const model::Scene truth = small_table(3);
  CellObserver camera(rgbd_camera(), truth, 7);
  const CellObservation seen = camera.observe(truth, nullptr, true);
  ASSERT_TRUE(seen.perception.has_value());
  EXPECT_TRUE(seen.perception->missing.empty());
  EXPECT_FALSE(seen.overlay_png.empty());
  ASSERT_EQ(seen.observation.scene.size(), truth.size());
  for (const model::SceneObject& o : seen.observation.scene.objects()) {
    ASSERT_TRUE(o.pose_sigma().has_value()) << o.id();
    ASSERT_TRUE(o.confidence().has_value()) << o.id();
    // the expected objects' ids; copies of one type may trade ids, so compare with the
    // nearest true object of the same type
    double nearest = 1.0;
    for (const model::SceneObject& t : truth.objects()) {
      if (!model::same_type(t.shape(), o.shape())) continue;
      nearest = std::min(nearest, geom::norm(t.footprint().centroid() - o.footprint().centroid()));
    }
    EXPECT_LT(nearest, 0.004) << o.id();
  }
  // the same seed, the same frame and estimate
  CellObserver again(rgbd_camera(), truth, 7);
  const CellObservation twice = again.observe(truth, nullptr, false);
  EXPECT_EQ(io::scene_to_json(twice.observation.scene), io::scene_to_json(seen.observation.scene));
}

TEST(CellObserver, APickingRunPlansOnFramesAndIsDeterministic) {
  const model::Scene truth = small_table(5);
  PickingOptions o;
  o.camera = rgbd_camera();
  o.max_attempts = 3;
  o.seed = 11;
  const auto run = [&] {
    const auto cell = physics::make_mujoco_cell(truth);
    return run_picking(*cell, o);
  };
  const PickingResult a = run();
  ASSERT_FALSE(a.attempts.empty());
  EXPECT_GE(compute_metrics(a).objects_picked, 1u);
  for (const AttemptRecord& r : a.attempts) {
    ASSERT_TRUE(r.perception.has_value());
    EXPECT_EQ(r.perception->found, r.objects_before);
  }
  const PickingResult b = run();
  ASSERT_EQ(a.attempts.size(), b.attempts.size());
  for (std::size_t i = 0; i < a.attempts.size(); ++i) {
    EXPECT_EQ(a.attempts[i].grasp, b.attempts[i].grasp);
    EXPECT_EQ(a.attempts[i].execution.picked, b.attempts[i].execution.picked);
  }
  EXPECT_EQ(io::picking_options_to_json(o)["perception"]["camera"]["width"], 640);
}

}  // namespace
}  // namespace mog::pick
