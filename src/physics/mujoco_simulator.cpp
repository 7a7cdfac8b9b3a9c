#include "mog/physics/mujoco_simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>

#include "mjcf.hpp"
#include "mog/geom/antipodal.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "mog/grasp/conditions.hpp"
#include "mujoco_runtime.hpp"
#include "strprintf.hpp"

namespace mog::physics {

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::success: return "success";
    case Verdict::failure: return "failure";
    case Verdict::inconclusive: return "inconclusive";
  }
  return "unknown";
}

std::string_view to_string(SuccessCriterion c) {
  switch (c) {
    case SuccessCriterion::lift: return "lift";
    case SuccessCriterion::gap: return "gap";
    case SuccessCriterion::lift_frictionless: return "lift-frictionless";
  }
  return "unknown";
}

std::optional<SuccessCriterion> parse_criterion(std::string_view text) {
  for (const auto c : {SuccessCriterion::lift, SuccessCriterion::gap, SuccessCriterion::lift_frictionless}) {
    if (to_string(c) == text) return c;
  }
  return std::nullopt;
}

namespace {

using detail::DataPtr;
using detail::ModelPtr;

// a simulation is inconclusive past these: nothing in a grasp moves at metres per second.
constexpr double kMaxSpeed = 3.0;        // m/s
constexpr double kMaxSpin = 300.0;       // rad/s
constexpr double kMinBaseHeight = -3e-3; // m: an object's origin below the table

// the simulation cannot be trusted; the message says why.
class Inconclusive : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using detail::strprintf;

// element offsets into MuJoCo's per-body arrays, in the pointer type's width.
constexpr std::ptrdiff_t at(int index, int stride, int offset = 0) {
  return static_cast<std::ptrdiff_t>(index) * stride + offset;
}

double yaw_of(const double* q) {  // quaternion w x y z
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

class MujocoSimulator final : public GraspSimulator {
 public:
  MujocoSimulator(const model::Scene& scene, const PhysicsOptions& options, std::span<const geom::Vec2> focus_W)
      : scene_(scene), options_(checked(options)), all_objects_(scene_, every_index(scene_)) {
    select_objects(focus_W);
    const std::string mjcf = detail::build_mjcf(scene_, simulated_, options_);
    close_model_ = detail::load_model(mjcf, load_error_);
    if (!close_model_) return;
    lift_model_.reset(mj_copyModel(nullptr, close_model_.get()));
    // MuJoCo keeps every contact time constant >= 2 steps, so the coarser lift step
    // softens contacts accordingly by itself.
    lift_model_->opt.timestep = options_.lift_timestep_s;
    frictionless_lift_model_.reset(mj_copyModel(nullptr, close_model_.get()));
    frictionless_lift_model_->opt.timestep = options_.lift_timestep_s;
    find_parts();
  }

  const PhysicsOptions& options() const override { return options_; }

  SimulationResult simulate(const grasp::Grasp& g, std::span<const std::size_t> group, bool record) const override;
  SimulationResult rest(double duration_s) const override;

 private:
  // options that would make step counts or buffers meaningless are programming errors.
  static const PhysicsOptions& checked(const PhysicsOptions& o) {
    const auto positive = [](double v, double max) { return std::isfinite(v) && v > 0.0 && v <= max; };
    const auto non_negative = [](double v, double max) { return std::isfinite(v) && v >= 0.0 && v <= max; };
    const bool ok = positive(o.timestep_s, 0.01) && positive(o.lift_timestep_s, 0.01) &&
                    positive(o.close_speed_mps, 10.0) && positive(o.object_density_kg_m3, 1e6) &&
                    non_negative(o.jaw_friction, 10.0) && non_negative(o.table_friction, 10.0) &&
                    non_negative(o.object_friction, 10.0) && non_negative(o.object_lift_friction, 10.0) &&
                    positive(o.lift_height_m, 1.0) && positive(o.lift_duration_s, 10.0) &&
                    non_negative(o.hold_duration_s, 10.0) && positive(o.max_close_duration_s, 100.0) &&
                    positive(o.rest_speed_mps, 10.0) && positive(o.rest_window_s, 1.0) &&
                    non_negative(o.preposition_clearance_m, 1.0) && non_negative(o.line_tolerance_m, 1.0) &&
                    non_negative(o.slip_tolerance_m, 1.0) && non_negative(o.neighbourhood_m, 100.0) &&
                    positive(o.max_penetration_m, 1.0) && positive(o.frame_interval_s, 10.0);
    if (!ok) throw std::invalid_argument("PhysicsOptions: a duration, speed, size or friction is out of range");
    return o;
  }

  static std::vector<std::size_t> every_index(const model::Scene& s) {
    std::vector<std::size_t> all(s.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    return all;
  }

  // objects the gripper can reach from anywhere in the focus hull, plus a margin for
  // objects they can push.
  void select_objects(std::span<const geom::Vec2> focus_W) {
    const double reach = grasp::gripper_reach(scene_.gripper());
    std::vector<geom::Vec2> hull = geom::convex_hull(focus_W);
    model_index_.assign(scene_.size(), -1);
    for (std::size_t i = 0; i < scene_.size(); ++i) {
      bool keep = focus_W.empty();
      const auto poly = scene_.object(i).footprint().vertices();
      if (hull.size() >= 3) {
        keep = geom::distance(hull, poly) <= reach + options_.neighbourhood_m;
      } else if (!hull.empty()) {
        // a point or a segment: sample it densely enough (every 1 mm).
        const geom::Vec2 a = hull.front();
        const geom::Vec2 b = hull.back();
        const auto samples = static_cast<std::size_t>(std::ceil(geom::norm(b - a) / 1e-3)) + 1;
        for (std::size_t k = 0; k <= samples && !keep; ++k) {
          const geom::Vec2 p = a + (static_cast<double>(k) / static_cast<double>(samples)) * (b - a);
          keep = geom::distance(poly, p) <= reach + options_.neighbourhood_m;
        }
      }
      if (keep) {
        model_index_[i] = static_cast<int>(simulated_.size());
        simulated_.push_back(i);
      }
    }
  }

  void find_parts() {
    const mjModel* m = close_model_.get();
    const auto joint = [m](const char* name) { return mj_name2id(m, mjOBJ_JOINT, name); };
    q_left_ = m->jnt_qposadr[joint(detail::kLeftJoint)];
    q_right_ = m->jnt_qposadr[joint(detail::kRightJoint)];
    q_lift_ = m->jnt_qposadr[joint(detail::kLiftJoint)];
    v_left_ = m->jnt_dofadr[joint(detail::kLeftJoint)];
    v_right_ = m->jnt_dofadr[joint(detail::kRightJoint)];
    v_lift_ = m->jnt_dofadr[joint(detail::kLiftJoint)];
    a_left_ = mj_name2id(m, mjOBJ_ACTUATOR, detail::kLeftMotor);
    a_right_ = mj_name2id(m, mjOBJ_ACTUATOR, detail::kRightMotor);
    a_lift_ = mj_name2id(m, mjOBJ_ACTUATOR, detail::kLiftServo);
    mocap_ = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, detail::kBaseBody)];
    for (std::size_t k = 0; k < simulated_.size(); ++k) {
      const std::string name = detail::object_body_name(k);
      const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
      body_.push_back(b);
      const int geom = mj_name2id(m, mjOBJ_GEOM, name.c_str());
      lift_model_->geom_friction[at(geom, 3)] = options_.object_lift_friction;
      lift_model_->geom_condim[geom] = 3;
    }
  }

  DataPtr acquire() const {
    {
      const std::lock_guard<std::mutex> lock(pool_mutex_);
      if (!pool_.empty()) {
        DataPtr d = std::move(pool_.back());
        pool_.pop_back();
        return d;
      }
    }
    return DataPtr(mj_makeData(close_model_.get()));
  }

  void release(DataPtr d) const {
    const std::lock_guard<std::mutex> lock(pool_mutex_);
    pool_.push_back(std::move(d));
  }

  // empty when the state is sound, else why the simulation cannot be trusted.
  std::string health(const mjModel* m, const mjData* d, double previous_time) const {
    const detail::WarningLog& log = detail::thread_warnings();
    if (log.count > 0) return "MuJoCo warning: " + log.last;
    for (int i = 0; i < mjNWARNING; ++i) {
      if (d->warning[i].number > 0) return "MuJoCo warning " + std::to_string(i) + " (bad state or full buffers)";
    }
    if (d->time < previous_time) return "MuJoCo reset the state (bad numbers)";
    for (int i = 0; i < m->nv; ++i) {
      if (!std::isfinite(d->qvel[i])) return "non-finite velocity";
    }
    for (std::size_t k = 0; k < simulated_.size(); ++k) {
      const double* v = d->cvel + at(body_[k], 6);  // angular, then linear
      const double spin = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      const double speed = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
      const std::string& id = scene_.object(simulated_[k]).id();
      if (speed > kMaxSpeed) return "energy blow-up: object " + id + strprintf(" moves at %.3g m/s", speed);
      if (spin > kMaxSpin) return "energy blow-up: object " + id + strprintf(" spins at %.3g rad/s", spin);
      if (d->xpos[at(body_[k], 3, 2)] < kMinBaseHeight) return "object " + id + " fell through the table";
    }
    for (int c = 0; c < d->ncon; ++c) {
      if (d->contact[c].dist < -options_.max_penetration_m) {
        return strprintf("contact penetration of %.2f mm between %s and %s", -1e3 * d->contact[c].dist,
                      body_label(m, d->contact[c].geom1).c_str(), body_label(m, d->contact[c].geom2).c_str());
      }
    }
    return {};
  }

  // final poses and tilts of every scene object.
  void store_final_state(const mjData* d, SimulationResult& r) const {
    r.final_poses.clear();
    r.final_tilt_rad.clear();
    for (std::size_t i = 0; i < scene_.size(); ++i) {
      const int k = model_index_[i];
      r.final_poses.push_back(k < 0 ? scene_.object(i).pose() : pose_of(d, static_cast<std::size_t>(k)));
      // xmat row-major: element 8 is the z component of the body's z axis.
      r.final_tilt_rad.push_back(k < 0 ? 0.0 : std::acos(std::clamp(d->xmat[at(body_[static_cast<std::size_t>(k)], 9, 8)], -1.0, 1.0)));
    }
  }

  // the object id, jaw or table a geom belongs to.
  std::string body_label(const mjModel* m, int geom) const {
    const int b = m->geom_bodyid[geom];
    for (std::size_t k = 0; k < body_.size(); ++k) {
      if (body_[k] == b) return "object " + scene_.object(simulated_[k]).id();
    }
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    return name != nullptr ? name : "the table";
  }

  geom::Pose2 pose_of(const mjData* d, std::size_t k) const {
    const int b = body_[k];
    return {d->xpos[at(b, 3)], d->xpos[at(b, 3, 1)], yaw_of(d->xquat + at(b, 4))};
  }

  void record(const mjData* d, const char* phase, double lift0, std::vector<Frame>& frames) const {
    Frame f;
    f.time_s = d->time;
    f.phase = phase;
    for (std::size_t i = 0; i < scene_.size(); ++i) {
      const int k = model_index_[i];
      f.poses.push_back(k < 0 ? scene_.object(i).pose() : pose_of(d, static_cast<std::size_t>(k)));
      f.heights_m.push_back(k < 0 ? 0.0 : d->xpos[at(body_[static_cast<std::size_t>(k)], 3, 2)]);
    }
    f.left_jaw_travel_m = d->qpos[q_left_];
    f.right_jaw_travel_m = d->qpos[q_right_];
    f.lift_m = d->qpos[q_lift_] - lift0;
    frames.push_back(std::move(f));
  }

  model::Scene scene_;
  PhysicsOptions options_;
  grasp::GraspEvaluator all_objects_;
  std::vector<std::size_t> simulated_;  // scene indices, in model order
  std::vector<int> model_index_;        // scene index -> model order, or -1
  ModelPtr close_model_;
  ModelPtr lift_model_;                 // the same with object_lift_friction and the lift step
  ModelPtr frictionless_lift_model_;    // the lift step, closing friction
  std::string load_error_;
  int q_left_ = 0, q_right_ = 0, q_lift_ = 0, v_left_ = 0, v_right_ = 0, v_lift_ = 0;
  int a_left_ = 0, a_right_ = 0, a_lift_ = 0, mocap_ = 0;
  std::vector<int> body_;  // object bodies, model order
  mutable std::mutex pool_mutex_;
  mutable std::vector<DataPtr> pool_;
};

SimulationResult MujocoSimulator::simulate(const grasp::Grasp& g, std::span<const std::size_t> group,
                                           bool record_frames) const {
  const auto wall_start = std::chrono::steady_clock::now();
  const PhysicsOptions& o = options_;
  const model::Gripper& gr = scene_.gripper();
  if (group.empty()) throw std::invalid_argument("simulate: the group is empty");
  for (const std::size_t i : group) {
    if (i >= scene_.size()) throw std::invalid_argument("simulate: group index " + std::to_string(i) + " is not in the scene");
  }
  SimulationResult r;
  r.criterion = o.criterion;
  for (const model::SceneObject& obj : scene_.objects()) r.final_poses.push_back(obj.pose());
  r.final_tilt_rad.assign(scene_.size(), 0.0);
  double smallest = std::numeric_limits<double>::infinity();
  for (const std::size_t i : group) {
    const double d = geom::min_final_diameter(scene_.object(i).shape().footprint);
    r.h_fmin_m += d;
    smallest = std::min(smallest, d);
  }
  const auto finish = [&](Verdict v, std::string reason) {
    r.verdict = v;
    r.reason = std::move(reason);
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return r;
  };
  if (!close_model_) return finish(Verdict::inconclusive, "MuJoCo could not build the scene: " + load_error_);
  const grasp::ConditionResult open = all_objects_.evaluate(g);
  if (open.collision) {
    const std::vector<std::size_t> hit = all_objects_.colliding_objects(g);
    return finish(Verdict::failure, "the open jaws land on object " + scene_.object(hit.front()).id());
  }
  for (const std::size_t i : group) {
    if (model_index_[i] < 0) return finish(Verdict::failure, "object " + scene_.object(i).id() + " is out of reach");
  }
  // an object left out of the model but within the gripper's reach would be a ghost.
  const double reach = grasp::gripper_reach(gr);
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    if (model_index_[i] < 0 && geom::distance(scene_.object(i).footprint().vertices(), geom::Vec2{g.x, g.y}) <= reach) {
      return finish(Verdict::inconclusive, "object " + scene_.object(i).id() + " is in reach but was left out of the model");
    }
  }

  const std::shared_lock<std::shared_mutex> engine(detail::engine_mutex());
  DataPtr data;
  mjData* d = nullptr;
  const mjModel* m = close_model_.get();
  detail::WarningLog& log = detail::thread_warnings();
  log = {};
  Verdict verdict = Verdict::inconclusive;
  std::string reason;
  try {
    data = acquire();
    d = data.get();
    if (d == nullptr) throw Inconclusive("MuJoCo could not allocate simulation data");
    mj_resetData(m, d);
    d->mocap_pos[at(mocap_, 3, 0)] = g.x;
    d->mocap_pos[at(mocap_, 3, 1)] = g.y;
    d->mocap_pos[at(mocap_, 3, 2)] = 0.0;
    d->mocap_quat[at(mocap_, 4, 0)] = std::cos(0.5 * g.theta);
    d->mocap_quat[at(mocap_, 4, 3)] = std::sin(0.5 * g.theta);
    // nothing lies between a jaw and the first object in S: start just before it.
    const double stroke = 0.5 * gr.opening_m - 0.5 * detail::kMinGap;
    d->qpos[q_left_] = std::clamp(open.b_left - o.preposition_clearance_m, 0.0, stroke);
    d->qpos[q_right_] = std::clamp(open.b_right - o.preposition_clearance_m, 0.0, stroke);
    d->qvel[v_left_] = o.close_speed_mps;
    d->qvel[v_right_] = o.close_speed_mps;
    d->ctrl[a_left_] = 1.0;
    d->ctrl[a_right_] = 1.0;
    d->ctrl[a_lift_] = 0.0;
    d->qfrc_applied[v_lift_] = (detail::kGripperMass + 2 * detail::kJawMass) * 9.81;  // gravity compensation
    mj_forward(m, d);
    const double lift0 = d->qpos[q_lift_];
    const auto frame_every = static_cast<std::size_t>(std::max(1.0, std::round(o.frame_interval_s / o.timestep_s)));
    if (record_frames) record(d, "close", lift0, r.frames);

    // close until both jaws rest: each moved less than rest_speed x window over the window.
    const auto window = static_cast<std::size_t>(std::max(1.0, std::round(o.rest_window_s / o.timestep_s)));
    const auto max_steps = static_cast<std::size_t>(std::ceil(o.max_close_duration_s / o.timestep_s));
    std::vector<std::pair<double, double>> history;
    history.reserve(max_steps + 1);
    history.emplace_back(d->qpos[q_left_], d->qpos[q_right_]);
    bool at_rest = false;
    for (std::size_t k = 0; k < max_steps && reason.empty(); ++k) {
      const double t = d->time;
      mj_step(m, d);
      ++r.steps;
      reason = health(m, d, t);
      history.emplace_back(d->qpos[q_left_], d->qpos[q_right_]);
      if (record_frames && r.steps % frame_every == 0) record(d, "close", lift0, r.frames);
      if (history.size() > window) {
        const auto& now = history.back();
        const auto& then = history[history.size() - 1 - window];
        const double limit = o.rest_speed_mps * o.rest_window_s;
        if (std::abs(now.first - then.first) < limit && std::abs(now.second - then.second) < limit) {
          at_rest = true;
          break;
        }
      }
    }
    if (reason.empty() && !at_rest) reason = strprintf("the jaws did not come to rest within %.3g s", o.max_close_duration_s);
    r.final_gap_m = gr.opening_m - d->qpos[q_left_] - d->qpos[q_right_];
    if (!reason.empty()) throw Inconclusive(reason);
    mj_kinematics(m, d);  // object poses at the end of the last step

    // which group objects still overlap the closed region between the inner faces.
    const double left_face = 0.5 * gr.opening_m - d->qpos[q_left_];
    const double right_face = -0.5 * gr.opening_m + d->qpos[q_right_];
    const grasp::Quad closed = grasp::oriented_rectangle(
        geom::Vec2{g.x, g.y} + (0.5 * (left_face + right_face)) * geom::unit_from_angle(g.theta),
        geom::unit_from_angle(g.theta), 0.5 * (left_face - right_face), 0.5 * gr.plate_length_m);
    std::string escaped;
    for (const std::size_t i : group) {
      const geom::ConvexPolygon now =
          scene_.object(i).shape().footprint.transformed(pose_of(d, static_cast<std::size_t>(model_index_[i])));
      if (geom::intersection_area(now.vertices(), grasp::ring(closed)) <= grasp::kAreaTolerance && escaped.empty()) {
        escaped = scene_.object(i).id();
      }
    }
    r.gap_criterion_met = escaped.empty() && r.final_gap_m >= r.h_fmin_m - 0.5 * smallest;

    const auto lift = [&](const mjModel* lm) {
      const std::size_t n = simulated_.size();
      std::vector<double> z0(n);
      for (std::size_t k = 0; k < n; ++k) z0[k] = d->xipos[at(body_[k], 3, 2)];
      const double start = d->time;
      const double dt = lm->opt.timestep;
      const auto steps = static_cast<std::size_t>(std::ceil((o.lift_duration_s + o.hold_duration_s) / dt));
      const auto lift_frame_every = static_cast<std::size_t>(std::max(1.0, std::round(o.frame_interval_s / dt)));
      for (std::size_t k = 0; k < steps; ++k) {
        const double tau = std::min(1.0, (d->time + dt - start) / o.lift_duration_s);
        d->ctrl[a_lift_] = lift0 + o.lift_height_m * tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
        const double t = d->time;
        mj_step(lm, d);
        ++r.steps;
        const std::string bad = health(lm, d, t);
        if (!bad.empty()) throw Inconclusive("while lifting: " + bad);
        if (record_frames && (k + 1) % lift_frame_every == 0) record(d, "lift", lift0, r.frames);
      }
      mj_kinematics(lm, d);
      const double rise = d->qpos[q_lift_] - lift0;
      if (rise < 0.8 * o.lift_height_m) throw Inconclusive(strprintf("the gripper rose only %.2f mm", 1e3 * rise));
      for (std::size_t k = 0; k < n; ++k) {
        if (d->xipos[at(body_[k], 3, 2)] - z0[k] >= rise - o.slip_tolerance_m) r.held.push_back(simulated_[k]);
      }
      std::string dropped;
      for (const std::size_t i : group) {
        if (std::find(r.held.begin(), r.held.end(), i) == r.held.end() && dropped.empty()) dropped = scene_.object(i).id();
      }
      return dropped;
    };

    switch (o.criterion) {
      case SuccessCriterion::gap:
        verdict = r.gap_criterion_met ? Verdict::success : Verdict::failure;
        if (!escaped.empty()) {
          reason = "object " + escaped + " escaped the jaws";
        } else if (verdict == Verdict::failure) {
          reason = strprintf("the jaws closed to %.2f mm, below h_fmin - tolerance = %.2f mm", 1e3 * r.final_gap_m,
                          1e3 * (r.h_fmin_m - 0.5 * smallest));
        }
        break;
      case SuccessCriterion::lift:
        if (!escaped.empty()) {
          verdict = Verdict::failure;
          reason = "object " + escaped + " escaped the jaws";
        } else if (r.final_gap_m < r.h_fmin_m - o.line_tolerance_m) {
          verdict = Verdict::failure;
          reason = strprintf("the jaws closed to %.2f mm < h_fmin = %.2f mm: the objects are not in a line", 1e3 * r.final_gap_m,
                          1e3 * r.h_fmin_m);
        } else {
          const std::string dropped = lift(lift_model_.get());
          verdict = dropped.empty() ? Verdict::success : Verdict::failure;
          if (!dropped.empty()) reason = "object " + dropped + " was not lifted";
        }
        break;
      case SuccessCriterion::lift_frictionless: {
        const std::string dropped = lift(frictionless_lift_model_.get());
        verdict = dropped.empty() ? Verdict::success : Verdict::failure;
        if (!dropped.empty()) reason = "object " + dropped + " was not lifted";
        break;
      }
    }
  } catch (const Inconclusive& e) {
    verdict = Verdict::inconclusive;
    reason = e.what();
  } catch (const detail::MujocoError& e) {
    verdict = Verdict::inconclusive;
    reason = std::string("MuJoCo error: ") + e.what();
  } catch (const std::bad_alloc&) {
    verdict = Verdict::inconclusive;
    reason = "out of memory";
  }
  if (d == nullptr) return finish(verdict, std::move(reason));
  mj_kinematics(m, d);  // positions of the final state, not of the last step's start
  store_final_state(d, r);
  r.sim_time_s = d->time;
  release(std::move(data));
  return finish(verdict, std::move(reason));
}

SimulationResult MujocoSimulator::rest(double duration_s) const {
  const auto wall_start = std::chrono::steady_clock::now();
  SimulationResult r;
  r.criterion = options_.criterion;
  r.verdict = Verdict::inconclusive;
  if (!close_model_) {
    r.reason = "MuJoCo could not build the scene: " + load_error_;
    return r;
  }
  const std::shared_lock<std::shared_mutex> engine(detail::engine_mutex());
  DataPtr data;
  mjData* d = nullptr;
  const mjModel* m = close_model_.get();
  detail::thread_warnings() = {};
  try {
    data = acquire();
    d = data.get();
    if (d == nullptr) throw detail::MujocoError("could not allocate simulation data");
    mj_resetData(m, d);
    d->mocap_pos[at(mocap_, 3, 2)] = 10.0;  // far above the table
    d->mocap_quat[at(mocap_, 4, 0)] = 1.0;
    d->qfrc_applied[v_lift_] = (detail::kGripperMass + 2 * detail::kJawMass) * 9.81;
    const auto steps = static_cast<std::size_t>(std::ceil(duration_s / options_.timestep_s));
    std::string bad;
    for (std::size_t k = 0; k < steps && bad.empty(); ++k) {
      const double t = d->time;
      mj_step(m, d);
      ++r.steps;
      bad = health(m, d, t);
    }
    r.verdict = bad.empty() ? Verdict::success : Verdict::inconclusive;
    r.reason = bad;
  } catch (const detail::MujocoError& e) {
    r.reason = std::string("MuJoCo error: ") + e.what();
  } catch (const std::bad_alloc&) {
    r.reason = "out of memory";
  }
  if (d == nullptr) return r;
  mj_kinematics(m, d);
  store_final_state(d, r);
  r.sim_time_s = d->time;
  release(std::move(data));
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace

std::unique_ptr<GraspSimulator> make_mujoco_simulator(const model::Scene& scene, const PhysicsOptions& options,
                                                      std::span<const geom::Vec2> focus_W) {
  return std::make_unique<MujocoSimulator>(scene, options, focus_W);
}

}  // namespace mog::physics
