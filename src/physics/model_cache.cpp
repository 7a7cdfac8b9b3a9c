#include "model_cache.hpp"

#include <algorithm>
#include <cmath>

#include "mjcf.hpp"

namespace mog::physics::detail {

namespace {

// MuJoCo 2.2's compiler (user_util.cc): q = qa * qb, then normalised.
void compiler_mulquat(double* res, const double* qa, const double* qb) {
  res[0] = qa[0] * qb[0] - qa[1] * qb[1] - qa[2] * qb[2] - qa[3] * qb[3];
  res[1] = qa[0] * qb[1] + qa[1] * qb[0] + qa[2] * qb[3] - qa[3] * qb[2];
  res[2] = qa[0] * qb[2] - qa[1] * qb[3] + qa[2] * qb[0] + qa[3] * qb[1];
  res[3] = qa[0] * qb[3] + qa[1] * qb[2] - qa[2] * qb[1] + qa[3] * qb[0];
  double nrm = 0;
  for (int i = 0; i < 4; ++i) nrm += res[i] * res[i];
  if (nrm < mjMINVAL) return;
  nrm = std::sqrt(nrm);
  for (int i = 0; i < 4; ++i) res[i] /= nrm;
}

// the quaternion of euler="0 0 yaw" as the compiler makes it (mjCAlternative::Set, the
// default sequence xyz): three moving-axis rotations accumulated, each product
// normalised, and the result normalised once more.
void compiler_yaw_quat(double yaw, double* quat) {
  const double euler[3] = {0.0, 0.0, yaw};
  double q[4] = {1.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    double rot[4] = {std::cos(euler[i] / 2), 0.0, 0.0, 0.0};
    rot[1 + i] = std::sin(euler[i] / 2);
    double tmp[4];
    compiler_mulquat(tmp, q, rot);
    std::copy(tmp, tmp + 4, q);
  }
  double nrm = 0;
  for (int i = 0; i < 4; ++i) nrm += q[i] * q[i];
  if (nrm >= mjMINVAL) {
    nrm = std::sqrt(nrm);
    for (int i = 0; i < 4; ++i) q[i] /= nrm;
  }
  std::copy(q, q + 4, quat);
}

// pooled data across the cache, so a long picking run does not keep one per structure.
constexpr std::size_t kPooledDataTotal = 16;
std::size_t& pooled_total() {
  static std::size_t n = 0;
  return n;
}
std::mutex& pooled_total_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

DataPtr CompiledStructure::acquire() const {
  {
    const std::lock_guard<std::mutex> lock(pool_mutex_);
    if (!pool_.empty()) {
      DataPtr d = std::move(pool_.back());
      pool_.pop_back();
      const std::lock_guard<std::mutex> total(pooled_total_mutex());
      --pooled_total();
      return d;
    }
  }
  return DataPtr(mj_makeData(model_.get()));
}

void CompiledStructure::release(DataPtr d) const {
  if (!d) return;
  const std::lock_guard<std::mutex> lock(pool_mutex_);
  const std::lock_guard<std::mutex> total(pooled_total_mutex());
  if (pool_.size() >= kPooledDataPerStructure || pooled_total() >= kPooledDataTotal) return;  // freed here
  pool_.push_back(std::move(d));
  ++pooled_total();
}

std::shared_ptr<const CompiledStructure> ModelCache::find(const std::string& key) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
  if (it == entries_.end()) return nullptr;
  std::rotate(it, it + 1, entries_.end());  // now the most recently used
  return entries_.back().structure;
}

std::shared_ptr<const CompiledStructure> ModelCache::insert(std::string key, ModelPtr model) {
  auto made = std::make_shared<const CompiledStructure>(std::move(model));
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
  if (it != entries_.end()) return it->structure;
  if (entries_.size() >= kModelCacheEntries) entries_.erase(entries_.begin());
  entries_.push_back({std::move(key), made});
  return made;
}

void ModelCache::clear() {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
}

ModelCache& model_cache() {
  // never destroyed: simulators held in static objects may outlive any destruction order.
  static ModelCache* cache = new ModelCache;
  return *cache;
}

void place_objects(mjModel* m, std::span<const int> bodies, std::span<const geom::Pose2> poses_W, mjData* scratch) {
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const int b = bodies[k];
    mjtNum* pos = m->body_pos + 3 * static_cast<std::ptrdiff_t>(b);
    mjtNum* quat = m->body_quat + 4 * static_cast<std::ptrdiff_t>(b);
    pos[0] = pose_number(poses_W[k].x);
    pos[1] = pose_number(poses_W[k].y);
    pos[2] = 0.0;
    compiler_yaw_quat(pose_number(poses_W[k].theta), quat);
    // a free joint's reference pose is the body's pose (the compiler copies it).
    if (m->body_jntnum[b] == 1 && m->jnt_type[m->body_jntadr[b]] == mjJNT_FREE) {
      const int adr = m->jnt_qposadr[m->body_jntadr[b]];
      std::copy(pos, pos + 3, m->qpos0 + adr);
      std::copy(quat, quat + 4, m->qpos0 + adr + 3);
      std::copy(m->qpos0 + adr, m->qpos0 + adr + 7, m->qpos_spring + adr);
    }
  }
  // as the compiler does: constants from a fresh state at qpos0.
  mj_resetData(m, scratch);
  mj_setConst(m, scratch);
}

}  // namespace mog::physics::detail
