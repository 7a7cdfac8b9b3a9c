#pragma once
// Random scenes of the paper's simulation protocol (sec. 7.2, as its released code does
// it): N objects of given classes lined up along y with small gaps, jittered across.

#include <cstdint>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "mog/model/object_shape.hpp"
#include "mog/model/rng.hpp"
#include "mog/model/scene.hpp"
#include "mog/experiments/scene_runner.hpp"

namespace mog::experiments {

/// Placement parameters; the defaults are the released code's.
struct ProtocolOptions {
  double gap_m = 0.001;                         ///< added to the two spacing widths between centres
  double jitter_m = 0.015;                      ///< centre offset across the row, uniform in +-jitter
  double yaw_rad = std::numbers::pi / 10.0;     ///< yaw uniform in +-yaw
  std::size_t max_attempts = 100000;            ///< object draws before giving up
};

/// The object classes of an N-object scene (N in 2..7), in row order:
///  2: t1 t1 (distinct) | 3: t1 t2 t3 | 4: t1 t2 t2 t3 | 5: t2 x3, t3 x2 | 6: t2 x4, t3 x2 |
///  7: t2 x7. For 5 the released code reused the 4-object draw; we use exactly five, of
///  the classes between the 4- and 6-object mixes (with a t1 the row would be 79 mm
///  long, beyond the 75 mm opening).
/// Throws std::invalid_argument outside 2..7.
std::vector<std::string> protocol_classes(std::size_t num_objects);

/// Draws distinct shapes of the classes of protocol_classes(n) from the library.
std::vector<const model::ObjectShape*> draw_protocol_shapes(std::size_t num_objects, const model::ObjectLibrary& library,
                                                            model::Rng& rng);

/// Lines the shapes up along y: centre i+1 lies gap + w_i + w_{i+1} beyond centre i (w
/// the shapes' spacing widths), each centre jittered in x and each yaw drawn. An object
/// overlapping one placed before it is redrawn (the released code redraws the whole row,
/// which for seven plates practically never succeeds). The row is centred on the
/// origin; object ids are the shape names. Throws std::runtime_error after
/// max_attempts object draws.
model::Scene place_in_a_row(const std::vector<const model::ObjectShape*>& shapes, model::Rng& rng,
                            const ProtocolOptions& options = {}, const model::Gripper& gripper = {});

/// The protocol's scene set for one class: `combinations` draws of shapes, each placed
/// `scenes_per_combination` times (the paper: 20 x 10), from one seed.
std::vector<model::Scene> protocol_scenes(std::size_t num_objects, std::size_t combinations,
                                          std::size_t scenes_per_combination, std::uint64_t seed,
                                          const model::ObjectLibrary& library, const ProtocolOptions& options = {});

/// The scenes of an experiment over several object counts under one index: scenes
/// [i x P, (i+1) x P) are object_counts[i]'s, P = combinations x scenes_per_combination,
/// drawn by protocol_scenes from seed + N (N the object count). A scene depends on the
/// seed and its index only, never on which others are asked for: an object count's
/// scenes, which come from one generator in sequence, are all generated the first time
/// one of them is needed, and kept until another count's are. Not thread-safe.
class ProtocolSceneSet {
 public:
  ProtocolSceneSet(std::vector<std::size_t> object_counts, std::size_t combinations, std::size_t scenes_per_combination,
                   std::uint64_t seed, model::ObjectLibrary library, const ProtocolOptions& options = {});

  /// Number of scenes: object counts x combinations x scenes per combination.
  [[nodiscard]] std::size_t size() const { return object_counts_.size() * per_count_; }
  /// The object count N of scene `index`.
  [[nodiscard]] std::size_t objects(std::size_t index) const { return object_counts_[index / per_count_]; }
  /// The scene's index among the scenes of its object count.
  [[nodiscard]] std::size_t position(std::size_t index) const { return index % per_count_; }
  /// The scene; the reference holds until a scene of another object count is asked for.
  const model::Scene& scene(std::size_t index);

 private:
  std::vector<std::size_t> object_counts_;
  std::size_t combinations_;
  std::size_t per_combination_;
  std::size_t per_count_;
  std::uint64_t seed_;
  model::ObjectLibrary library_;
  ProtocolOptions options_;
  std::size_t cached_count_ = 0;  ///< index into object_counts_ of `cached_`
  std::vector<model::Scene> cached_;
};

/// A scene-indexed experiment over the scenes of a ProtocolSceneSet: scene g's records
/// are run(scene, its object count, its position among that count's scenes).
SceneExperiment protocol_scene_experiment(
    std::string name, io::Json options, std::shared_ptr<ProtocolSceneSet> scenes,
    std::function<io::Json(const model::Scene& scene, std::size_t objects, std::size_t position)> run);

}  // namespace mog::experiments
