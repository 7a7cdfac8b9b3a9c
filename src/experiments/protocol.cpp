#include "mog/experiments/protocol.hpp"

#include <algorithm>
#include <stdexcept>

#include "mog/geom/polygon_ops.hpp"
#include "mog/model/limits.hpp"

namespace mog::experiments {

std::vector<std::string> protocol_classes(std::size_t n) {
  switch (n) {
    case 2: return {"t1", "t1"};
    case 3: return {"t1", "t2", "t3"};
    case 4: return {"t1", "t2", "t2", "t3"};
    case 5: return {"t2", "t2", "t2", "t3", "t3"};
    case 6: return {"t2", "t2", "t2", "t2", "t3", "t3"};
    case 7: return {"t2", "t2", "t2", "t2", "t2", "t2", "t2"};
    default: throw std::invalid_argument("the protocol has scenes of 2 to 7 objects, not " + std::to_string(n));
  }
}

std::vector<const model::ObjectShape*> draw_protocol_shapes(std::size_t n, const model::ObjectLibrary& library,
                                                            model::Rng& rng) {
  const std::vector<std::string> classes = protocol_classes(n);
  std::vector<const model::ObjectShape*> drawn;
  for (const std::string& cls : classes) {
    std::vector<const model::ObjectShape*> pool;
    for (const model::ObjectShape& s : library.shapes()) {
      if (s.object_class == cls && std::find(drawn.begin(), drawn.end(), &s) == drawn.end()) pool.push_back(&s);
    }
    if (pool.empty()) throw std::runtime_error("the library has too few shapes of class " + cls);
    drawn.push_back(pool[rng.below(pool.size())]);
  }
  return drawn;
}

model::Scene place_in_a_row(const std::vector<const model::ObjectShape*>& shapes, model::Rng& rng,
                            const ProtocolOptions& o, const model::Gripper& gripper) {
  // centres along y before centring: the first at gap + w_0, then + gap + w_i + w_{i+1}.
  std::vector<double> ys;
  double y = 0.0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    y += o.gap_m + shapes[i]->spacing_width_m + (i > 0 ? shapes[i - 1]->spacing_width_m : 0.0);
    ys.push_back(y);
  }
  const double mid = 0.5 * (ys.front() + ys.back());
  // objects are drawn one at a time, each redrawn until it clears the ones before it; a
  // row stuck for `kRedraws` draws of one object starts over. Rejecting whole rows, as
  // the released code does, almost never succeeds for seven 50 mm plates 9 mm apart.
  constexpr std::size_t kRedraws = 200;
  std::size_t attempts = 0;
  while (attempts < o.max_attempts) {
    std::vector<model::SceneObject> objects;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      bool placed = false;
      for (std::size_t k = 0; k < kRedraws && !placed && attempts < o.max_attempts; ++k, ++attempts) {
        const double x = rng.uniform(-o.jitter_m, o.jitter_m);
        const double yaw = rng.uniform(-o.yaw_rad, o.yaw_rad);
        model::SceneObject candidate(shapes[i]->name, *shapes[i], geom::Pose2{x, ys[i] - mid, yaw});
        placed = std::none_of(objects.begin(), objects.end(), [&](const model::SceneObject& other) {
          return geom::intersects(other.footprint().vertices(), candidate.footprint().vertices());
        });
        if (placed) objects.push_back(std::move(candidate));
      }
      if (!placed) break;
    }
    if (objects.size() == shapes.size()) return model::Scene::make(std::move(objects), gripper);
  }
  throw std::runtime_error("no overlap-free placement in " + std::to_string(o.max_attempts) + " draws");
}

std::vector<model::Scene> protocol_scenes(std::size_t n, std::size_t combinations, std::size_t per_combination,
                                          std::uint64_t seed, const model::ObjectLibrary& library,
                                          const ProtocolOptions& options) {
  model::Rng rng(seed);
  std::vector<model::Scene> scenes;
  scenes.reserve(combinations * per_combination);
  for (std::size_t c = 0; c < combinations; ++c) {
    const std::vector<const model::ObjectShape*> shapes = draw_protocol_shapes(n, library, rng);
    for (std::size_t k = 0; k < per_combination; ++k) scenes.push_back(place_in_a_row(shapes, rng, options));
  }
  return scenes;
}

ProtocolSceneSet::ProtocolSceneSet(std::vector<std::size_t> object_counts, std::size_t combinations,
                                   std::size_t scenes_per_combination, std::uint64_t seed, model::ObjectLibrary library,
                                   const ProtocolOptions& options)
    : object_counts_(std::move(object_counts)),
      combinations_(combinations),
      per_combination_(scenes_per_combination),
      per_count_(combinations * scenes_per_combination),
      seed_(seed),
      library_(std::move(library)),
      options_(options) {}

const model::Scene& ProtocolSceneSet::scene(std::size_t index) {
  const std::size_t count = index / per_count_;
  if (cached_.empty() || cached_count_ != count) {
    const std::size_t n = object_counts_[count];
    cached_ = protocol_scenes(n, combinations_, per_combination_, seed_ + n, library_, options_);
    cached_count_ = count;
  }
  return cached_[index % per_count_];
}

SceneExperiment protocol_scene_experiment(
    std::string name, io::Json options, std::shared_ptr<ProtocolSceneSet> scenes,
    std::function<io::Json(const model::Scene& scene, std::size_t objects, std::size_t position)> run) {
  SceneExperiment e;
  e.name = std::move(name);
  e.options = std::move(options);
  e.scenes = scenes->size();
  e.run_scene = [scenes = std::move(scenes), run = std::move(run)](std::size_t g) {
    return run(scenes->scene(g), scenes->objects(g), scenes->position(g));
  };
  return e;
}

}  // namespace mog::experiments
