// The compiled-structure cache: a model moved to new poses is the model a compile at
// those poses gives, byte for byte; worlds of one structure share it; a simulator built
// from the cache simulates exactly as one built from a fresh compile.

#include "model_cache.hpp"

#include <cstring>

#include <gtest/gtest.h>

#include "mjcf.hpp"
#include "mog/io/library_json.hpp"
#include "mog/physics/mujoco_simulator.hpp"

namespace mog::physics::detail {
namespace {

model::SceneObject obj(const char* id, const char* shape_name, double x, double y, double yaw) {
  return {id, *io::builtin_library().find(shape_name), {x, y, yaw}};
}

// two placements of the same shapes in the same order: meshes (t1 prisms) and boxes.
model::Scene placement_a() {
  return model::Scene::make({obj("tri", "red_triangle", -0.05, 0.004, 0.3), obj("hex", "pink_hex", 0.002, -0.003, -1.2),
                             obj("plate", "r_1", 0.06, 0.001, 1.5), obj("cube", "small_yellow_cube", 0.0, 0.07, 2.0)});
}
model::Scene placement_b() {
  return model::Scene::make({obj("tri", "red_triangle", -0.048, -0.011, -0.7), obj("hex", "pink_hex", 0.005, 0.006, 0.45),
                             obj("plate", "r_1", 0.062, -0.002, 1.6), obj("cube", "small_yellow_cube", -0.004, 0.072, -0.001)});
}

std::vector<std::size_t> all(const model::Scene& s) {
  std::vector<std::size_t> g(s.size());
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = i;
  return g;
}

ModelPtr compile(const model::Scene& s, const PhysicsOptions& o, bool carry) {
  std::string error;
  ModelPtr m = load_model(build_mjcf(s, all(s), o, carry), error);
  EXPECT_TRUE(m) << error;
  return m;
}

void expect_identical(const mjModel* a, const mjModel* b) {
  ASSERT_EQ(a->nbuffer, b->nbuffer);
  EXPECT_EQ(std::memcmp(a->buffer, b->buffer, static_cast<std::size_t>(a->nbuffer)), 0) << "model arrays differ";
  EXPECT_EQ(std::memcmp(&a->opt, &b->opt, sizeof a->opt), 0) << "options differ";
  EXPECT_EQ(std::memcmp(&a->stat, &b->stat, sizeof a->stat), 0) << "statistics differ";
  EXPECT_EQ(a->nstack, b->nstack);
}

void expect_placed_equals_compiled(const PhysicsOptions& o, bool carry) {
  const model::Scene a = placement_a();
  const model::Scene b = placement_b();
  const ModelPtr direct = compile(b, o, carry);
  const ModelPtr moved = compile(a, o, carry);
  ASSERT_TRUE(direct && moved);
  std::vector<int> bodies;
  std::vector<geom::Pose2> poses;
  for (std::size_t k = 0; k < b.size(); ++k) {
    bodies.push_back(mj_name2id(moved.get(), mjOBJ_BODY, object_body_name(k).c_str()));
    poses.push_back(b.object(k).pose());
  }
  const DataPtr scratch(mj_makeData(moved.get()));
  // a used state must not leak into the constants.
  scratch->mocap_pos[0] = 0.3;
  scratch->qpos[0] = 0.01;
  place_objects(moved.get(), bodies, poses, scratch.get());
  expect_identical(moved.get(), direct.get());
}

TEST(ModelCache, PlacedModelIsTheCompiledModelByteForByte) { expect_placed_equals_compiled({}, false); }

TEST(ModelCache, PlacedModelWithCarryJointsIsTheCompiledModel) { expect_placed_equals_compiled({}, true); }

TEST(ModelCache, PlacedModelOfFreeBodiesIsTheCompiledModel) {
  PhysicsOptions o;
  o.planar_objects = false;  // free joints: their reference poses move with the bodies
  expect_placed_equals_compiled(o, false);
}

TEST(ModelCache, ModelTextWithoutPosesIsTheSameForEveryPlacement) {
  const PhysicsOptions o;
  const model::Scene a = placement_a();
  const model::Scene b = placement_b();
  const auto structure = [&](const model::Scene& s, std::span<const std::size_t> objects, const PhysicsOptions& po,
                             bool carry) { return build_mjcf_text(s, objects, po, carry).structure; };
  EXPECT_EQ(structure(a, all(a), o, false), structure(b, all(b), o, false));
  EXPECT_NE(build_mjcf(a, all(a), o, false), build_mjcf(b, all(b), o, false));
  EXPECT_EQ(build_mjcf_text(a, all(a), o, false).text, build_mjcf(a, all(a), o, false));
  // anything else makes another structure: the shapes' order, options, carry joints.
  const std::vector<std::size_t> reversed{3, 2, 1, 0};
  EXPECT_NE(structure(a, all(a), o, false), structure(a, reversed, o, false));
  PhysicsOptions slower;
  slower.close_speed_mps = 0.1;
  EXPECT_NE(structure(a, all(a), o, false), structure(a, all(a), slower, false));
  EXPECT_NE(structure(a, all(a), o, false), structure(a, all(a), o, true));
}

TEST(ModelCache, PoseNumbersAreTheTextsNumbers) {
  EXPECT_EQ(pose_number(0.1), 0.1);
  EXPECT_EQ(pose_number(1.0 / 3.0), 0.333333333333);
  EXPECT_EQ(pose_number(-2.5e-7), -2.5e-7);
}

TEST(ModelCache, FindsWhatWasInsertedAndForgetsTheLeastRecentlyUsed) {
  ModelCache cache;
  const PhysicsOptions o;
  const model::Scene a = placement_a();
  EXPECT_EQ(cache.find("k0"), nullptr);
  const auto first = cache.insert("k0", compile(a, o, false));
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(cache.find("k0"), first);
  // a second insert of the same key keeps the first structure.
  EXPECT_EQ(cache.insert("k0", compile(a, o, false)), first);
  for (std::size_t k = 1; k < kModelCacheEntries; ++k) {
    std::string key = "k";
    key += std::to_string(k);
    cache.insert(key, compile(a, o, false));
  }
  EXPECT_EQ(cache.find("k0"), first);  // used last: k1 is now the oldest
  cache.insert("new", compile(a, o, false));
  EXPECT_EQ(cache.find("k1"), nullptr);
  EXPECT_EQ(cache.find("k0"), first);
  cache.clear();
  EXPECT_EQ(cache.find("k0"), nullptr);
  // a structure outlives its eviction while someone holds it.
  EXPECT_NE(first->model(), nullptr);
}

TEST(ModelCache, PooledDataIsReused) {
  const CompiledStructure s(compile(placement_a(), {}, false));
  DataPtr d = s.acquire();
  ASSERT_TRUE(d);
  const mjData* raw = d.get();
  s.release(std::move(d));
  EXPECT_EQ(s.acquire().get(), raw);
}

TEST(ModelCache, CachedSimulatorSimulatesAsAFreshOne) {
  const model::Scene a = placement_a();
  const model::Scene b = placement_b();
  const grasp::Grasp g{0.005, 0.006, 1.5707963267948966};  // across the hexagon, between its neighbours
  const std::vector<std::size_t> group{1};
  model_cache().clear();
  const SimulationResult fresh = make_mujoco_simulator(b)->simulate(g, group);
  model_cache().clear();
  (void)make_mujoco_simulator(a);  // the structure compiled at placement a
  const SimulationResult cached = make_mujoco_simulator(b)->simulate(g, group);
  EXPECT_GT(fresh.steps, 50u) << fresh.reason;
  EXPECT_EQ(fresh.verdict, cached.verdict);
  EXPECT_EQ(fresh.reason, cached.reason);
  EXPECT_EQ(fresh.steps, cached.steps);
  EXPECT_EQ(fresh.final_gap_m, cached.final_gap_m);
  ASSERT_EQ(fresh.final_poses.size(), cached.final_poses.size());
  for (std::size_t i = 0; i < fresh.final_poses.size(); ++i) {
    EXPECT_EQ(fresh.final_poses[i].x, cached.final_poses[i].x);
    EXPECT_EQ(fresh.final_poses[i].y, cached.final_poses[i].y);
    EXPECT_EQ(fresh.final_poses[i].theta, cached.final_poses[i].theta);
  }
}

}  // namespace
}  // namespace mog::physics::detail
