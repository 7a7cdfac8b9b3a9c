#pragma once
// Compiled models reused across simulators of the same structure: a process that plans
// repeatedly (the experiments, the picking loop, the Python module) compiles each
// structure once and afterwards only moves its object bodies to the new poses. Private to
// physics.

#include <mujoco/mujoco.h>

#include <cstddef>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "mog/geom/pose2.hpp"
#include "mujoco_runtime.hpp"

namespace mog::physics::detail {

/// One compiled structure and the simulation data its runs reuse. Thread-safe; not
/// copyable. The model is read-only after construction.
class CompiledStructure {
 public:
  explicit CompiledStructure(ModelPtr model) : model_(std::move(model)) {}
  CompiledStructure(const CompiledStructure&) = delete;
  CompiledStructure& operator=(const CompiledStructure&) = delete;

  /// The model as compiled, its object bodies at the poses of the first compile.
  [[nodiscard]] const mjModel* model() const { return model_.get(); }
  /// Simulation data sized for this structure: a pooled one, or a new one (null when
  /// MuJoCo cannot allocate). Its contents are unspecified: reset it before use.
  [[nodiscard]] DataPtr acquire() const;
  /// Returns data to the pool (or frees it when the cache already keeps enough).
  void release(DataPtr d) const;

 private:
  ModelPtr model_;
  mutable std::mutex pool_mutex_;
  mutable std::vector<DataPtr> pool_;
};

/// Compiled structures by key (the model text without the objects' poses), the most
/// recently used kModelCacheEntries of them. Process-wide and thread-safe.
class ModelCache {
 public:
  /// The structure of `key`, or null when it is not cached.
  [[nodiscard]] std::shared_ptr<const CompiledStructure> find(const std::string& key);
  /// Caches `model` (compiled from the text of `key` with poses) under `key`, unless
  /// another thread did first; returns the cached structure.
  std::shared_ptr<const CompiledStructure> insert(std::string key, ModelPtr model);
  /// Forgets every structure (benchmarks of a first build in a warm process).
  void clear();

 private:
  struct Entry {
    std::string key;
    std::shared_ptr<const CompiledStructure> structure;
  };
  std::mutex mutex_;
  std::vector<Entry> entries_;  // most recently used last
};

/// Structures kept (each a compiled model, 30-200 kB, and up to kPooledDataPerStructure
/// simulation data of 0.1-2 MB): more than the groups the picking loop plans on one table.
inline constexpr std::size_t kModelCacheEntries = 64;
/// Simulation data kept per structure: as many as checks run at once in the planner's
/// usual settings.
inline constexpr std::size_t kPooledDataPerStructure = 2;

/// The process's cache.
ModelCache& model_cache();

/// Moves the object bodies `bodies` of `m`, a model compiled from build_mjcf's text, to
/// `poses_W` (world frame) exactly as the compiler would have placed them from the text
/// (positions and yaws rounded as written there, the yaw's quaternion made as MuJoCo
/// 2.2's compiler makes it from euler="0 0 yaw"), free joints' reference poses with them,
/// then recomputes the model's constants with `scratch` (mj_setConst on freshly reset
/// data), so the result is the model a compile at `poses_W` gives, byte for byte.
void place_objects(mjModel* m, std::span<const int> bodies, std::span<const geom::Pose2> poses_W, mjData* scratch);

}  // namespace mog::physics::detail
