#include "mujoco_world.hpp"

#include <algorithm>
#include <cmath>
#include <shared_mutex>

#include "mjcf.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "strprintf.hpp"

namespace mog::physics::detail {

namespace {

// a simulation is inconclusive past these: nothing in a grasp moves at metres per second.
constexpr double kMaxSpeed = 3.0;        // m/s
constexpr double kMaxSpin = 300.0;       // rad/s
constexpr double kMinBaseHeight = -3e-3; // m: an object's origin below the table

// the line stop trusts a narrow gap only with contacts no deeper than this: they are
// 0.01-0.05 mm deep at 100 N.
constexpr double kNarrowStopMaxDepth = 2e-4;  // m

// the deepest penetration of any contact now (m; 0 without contacts).
double deepest_contact(const mjData* d) {
  double deepest = 0.0;
  for (int i = 0; i < d->ncon; ++i) deepest = std::max(deepest, -d->contact[i].dist);
  return deepest;
}

// element offsets into MuJoCo's per-body arrays, in the pointer type's width.
constexpr std::ptrdiff_t at(int index, int stride, int offset = 0) {
  return static_cast<std::ptrdiff_t>(index) * stride + offset;
}

double yaw_of(const double* q) {  // quaternion w x y z
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

std::vector<std::size_t> every_index(const model::Scene& s) {
  std::vector<std::size_t> all(s.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

}  // namespace

const PhysicsOptions& checked(const PhysicsOptions& o) {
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
                  positive(o.max_penetration_m, 1.0) && positive(o.frame_interval_s, 10.0) &&
                  non_negative(o.object_mass_kg, 1e4) && positive(o.jaw_mass_kg, 1e6) &&
                  non_negative(o.fixed_close_duration_s, 100.0) && non_negative(o.line_stop_window_s, 10.0) &&
                  non_negative(o.line_stop_margin_m, 1.0);
  if (!ok) throw std::invalid_argument("PhysicsOptions: a duration, speed, size or friction is out of range");
  return o;
}

double minimum_jerk(double tau) { return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau)); }

double minimum_jerk_duration(double distance_m, double max_speed_mps, double max_acceleration_mps2) {
  // peak speed 1.875 D / T, peak acceleration 10 / sqrt(3) D / T^2.
  const double d = std::abs(distance_m);
  return std::max({1.875 * d / max_speed_mps, std::sqrt(5.7735026918962573 * d / max_acceleration_mps2), 1e-3});
}

MujocoWorld::MujocoWorld(const model::Scene& scene, const PhysicsOptions& options, std::span<const geom::Vec2> focus_W,
                         bool carry_joints)
    : scene_(scene), options_(checked(options)), all_objects_(scene_, every_index(scene_)) {
  select_objects(focus_W);
  load(carry_joints);
}

// a structure (the model without the objects' poses) is compiled once per process; each
// world copies it and moves the copy's object bodies to its scene's poses, which gives
// the model a compile at those poses would, byte for byte.
void MujocoWorld::load(bool carry_joints) {
  MjcfText mjcf = build_mjcf_text(scene_, simulated_, options_, carry_joints);
  structure_ = model_cache().find(mjcf.structure);
  // compiled here from this text: its bodies are where they belong already.
  bool placed = false;
  if (!structure_) {
    ModelPtr compiled = load_model(mjcf.text, load_error_);
    if (!compiled) return;
    const mjModel* mine = compiled.get();
    structure_ = model_cache().insert(std::move(mjcf.structure), std::move(compiled));
    placed = structure_->model() == mine;
  }
  const std::shared_lock<std::shared_mutex> engine(engine_mutex());
  close_model_.reset(mj_copyModel(nullptr, structure_->model()));
  if (!close_model_) {
    load_error_ = "MuJoCo could not allocate the model";
    return;
  }
  find_parts(carry_joints);
  if (!placed) {
    DataPtr scratch = structure_->acquire();
    if (!scratch) {
      close_model_.reset();
      load_error_ = "MuJoCo could not allocate the model";
      return;
    }
    std::vector<geom::Pose2> poses;
    for (const std::size_t i : simulated_) poses.push_back(scene_.object(i).pose());
    place_objects(close_model_.get(), body_, poses, scratch.get());
    structure_->release(std::move(scratch));
  }
  lift_model_.reset(mj_copyModel(nullptr, close_model_.get()));
  frictionless_lift_model_.reset(mj_copyModel(nullptr, close_model_.get()));
  if (!lift_model_ || !frictionless_lift_model_) {
    close_model_.reset();
    load_error_ = "MuJoCo could not allocate the model";
    return;
  }
  // MuJoCo keeps every contact time constant >= 2 steps, so the coarser lift step
  // softens contacts accordingly by itself.
  lift_model_->opt.timestep = options_.lift_timestep_s;
  frictionless_lift_model_->opt.timestep = options_.lift_timestep_s;
  // every geom of an object body (one for a prism, one per wall for a hollow object).
  for (int geom = 0; geom < close_model_->ngeom; ++geom) {
    if (std::find(body_.begin(), body_.end(), close_model_->geom_bodyid[geom]) == body_.end()) continue;
    lift_model_->geom_friction[at(geom, 3)] = options_.object_lift_friction;
    lift_model_->geom_condim[geom] = 3;
  }
}

// objects the gripper can reach from anywhere in the focus hull, plus a margin for
// objects they can push.
void MujocoWorld::select_objects(std::span<const geom::Vec2> focus_W) {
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

void MujocoWorld::find_parts(bool carry_joints) {
  const mjModel* m = close_model_.get();
  const auto joint = [m](const char* name) { return mj_name2id(m, mjOBJ_JOINT, name); };
  q_left_ = m->jnt_qposadr[joint(kLeftJoint)];
  q_right_ = m->jnt_qposadr[joint(kRightJoint)];
  q_lift_ = m->jnt_qposadr[joint(kLiftJoint)];
  v_left_ = m->jnt_dofadr[joint(kLeftJoint)];
  v_right_ = m->jnt_dofadr[joint(kRightJoint)];
  v_lift_ = m->jnt_dofadr[joint(kLiftJoint)];
  a_left_ = mj_name2id(m, mjOBJ_ACTUATOR, kLeftMotor);
  a_right_ = mj_name2id(m, mjOBJ_ACTUATOR, kRightMotor);
  a_lift_ = mj_name2id(m, mjOBJ_ACTUATOR, kLiftServo);
  mocap_ = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, kBaseBody)];
  if (carry_joints) {
    q_carry_x_ = m->jnt_qposadr[joint(kCarryXJoint)];
    q_carry_y_ = m->jnt_qposadr[joint(kCarryYJoint)];
    a_carry_x_ = mj_name2id(m, mjOBJ_ACTUATOR, kCarryXServo);
    a_carry_y_ = mj_name2id(m, mjOBJ_ACTUATOR, kCarryYServo);
  }
  for (std::size_t k = 0; k < simulated_.size(); ++k) {
    body_.push_back(mj_name2id(m, mjOBJ_BODY, object_body_name(k).c_str()));
  }
}

// the data of every model of one structure has the same sizes: worlds of a structure
// share its pool.
DataPtr MujocoWorld::acquire() const { return structure_->acquire(); }

void MujocoWorld::release(DataPtr d) const { structure_->release(std::move(d)); }

// empty when the state is sound, else why the simulation cannot be trusted.
std::string MujocoWorld::health(const mjModel* m, const mjData* d, double previous_time) const {
  const WarningLog& log = thread_warnings();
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

// the object id, jaw or table a geom belongs to.
std::string MujocoWorld::body_label(const mjModel* m, int geom) const {
  const int b = m->geom_bodyid[geom];
  for (std::size_t k = 0; k < body_.size(); ++k) {
    if (body_[k] == b) return "object " + scene_.object(simulated_[k]).id();
  }
  const char* name = mj_id2name(m, mjOBJ_BODY, b);
  return name != nullptr ? name : "the table";
}

geom::Pose2 MujocoWorld::pose_of(const mjData* d, std::size_t k) const {
  const int b = body_[k];
  return {d->xpos[at(b, 3)], d->xpos[at(b, 3, 1)], yaw_of(d->xquat + at(b, 4))};
}

geom::Vec2 MujocoWorld::gripper_position(const Run& run) const {
  const geom::Vec2 c{run.grasp.x, run.grasp.y};
  if (q_carry_x_ < 0) return c;
  const mjData* d = run.data.get();
  const geom::Pose2 base{0.0, 0.0, run.grasp.theta};
  return c + base.rotate({d->qpos[q_carry_x_], d->qpos[q_carry_y_]});
}

void MujocoWorld::record(Run& run, const char* phase) const {
  const mjData* d = run.data.get();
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
  f.lift_m = d->qpos[q_lift_] - run.lift0;
  f.gripper_offset_m = gripper_position(run) - geom::Vec2{run.grasp.x, run.grasp.y};
  run.result->frames.push_back(std::move(f));
  run.next_frame_time_s = d->time + options_.frame_interval_s - 1e-9;
}

void MujocoWorld::step(Run& run, const mjModel* m, const Phase& phase) const {
  mjData* d = run.data.get();
  const double t = d->time;
  mj_step(m, d);
  ++run.result->steps;
  const std::string bad = health(m, d, t);
  if (!bad.empty()) throw Inconclusive(std::string("while ") + phase.doing + ": " + bad);
  if (run.record && d->time >= run.next_frame_time_s) record(run, phase.name);
}

void MujocoWorld::start(Run& run, const grasp::Grasp& g, const grasp::ConditionResult& open, bool record,
                        SimulationResult& result) const {
  const PhysicsOptions& o = options_;
  const model::Gripper& gr = scene_.gripper();
  const mjModel* m = close_model_.get();
  run.grasp = g;
  run.record = record;
  run.result = &result;
  run.data = acquire();
  mjData* d = run.data.get();
  if (d == nullptr) throw Inconclusive("MuJoCo could not allocate simulation data");
  mj_resetData(m, d);
  d->mocap_pos[at(mocap_, 3, 0)] = g.x;
  d->mocap_pos[at(mocap_, 3, 1)] = g.y;
  d->mocap_pos[at(mocap_, 3, 2)] = 0.0;
  d->mocap_quat[at(mocap_, 4, 0)] = std::cos(0.5 * g.theta);
  d->mocap_quat[at(mocap_, 4, 3)] = std::sin(0.5 * g.theta);
  // nothing lies between a jaw and the first object in S: start just before it.
  const double stroke = 0.5 * gr.opening_m - 0.5 * kMinGap;
  d->qpos[q_left_] = std::clamp(open.b_left - o.preposition_clearance_m, 0.0, stroke);
  d->qpos[q_right_] = std::clamp(open.b_right - o.preposition_clearance_m, 0.0, stroke);
  // damped jaws start at their free closing speed; undamped ones start at rest.
  const double v0 = o.damped_jaws ? o.close_speed_mps : 0.0;
  d->qvel[v_left_] = v0;
  d->qvel[v_right_] = v0;
  d->ctrl[a_left_] = 1.0;
  d->ctrl[a_right_] = 1.0;
  d->ctrl[a_lift_] = 0.0;
  d->qfrc_applied[v_lift_] = (kGripperMass + 2 * options_.jaw_mass_kg) * 9.81;  // gravity compensation
  mj_forward(m, d);
  run.lift0 = d->qpos[q_lift_];
  run.carried_m = {};
  run.next_frame_time_s = 0.0;
  if (record) MujocoWorld::record(run, kClosePhase.name);
}

void MujocoWorld::start_away(Run& run, SimulationResult& result) const {
  const mjModel* m = close_model_.get();
  run.grasp = {};
  run.record = false;
  run.result = &result;
  run.data = acquire();
  mjData* d = run.data.get();
  if (d == nullptr) throw Inconclusive("MuJoCo could not allocate simulation data");
  mj_resetData(m, d);
  d->mocap_pos[at(mocap_, 3, 2)] = 10.0;  // far above the table
  d->mocap_quat[at(mocap_, 4, 0)] = 1.0;
  d->qfrc_applied[v_lift_] = (kGripperMass + 2 * options_.jaw_mass_kg) * 9.81;
  run.lift0 = d->qpos[q_lift_];
}

CloseEnd MujocoWorld::close(Run& run, std::span<const std::size_t> watched, double narrow_gap_m,
                            double narrow_window_s) const {
  const PhysicsOptions& o = options_;
  const mjModel* m = close_model_.get();
  mjData* d = run.data.get();
  // close until both jaws rest: each moved less than rest_speed x window over the window.
  const auto window = static_cast<std::size_t>(std::max(1.0, std::round(o.rest_window_s / o.timestep_s)));
  const auto max_steps = static_cast<std::size_t>(std::ceil(o.max_close_duration_s / o.timestep_s));
  std::vector<std::pair<double, double>> history;
  history.reserve(max_steps + 1);
  history.emplace_back(d->qpos[q_left_], d->qpos[q_right_]);
  const double limit = o.rest_speed_mps * o.rest_window_s;
  // mj_kinematics normalises the quaternions of qpos and of the mocap base in place,
  // which would change the run in its last bits: the test restores them.
  const auto nq = static_cast<std::size_t>(m->nq);
  const std::size_t nmocap = 4 * static_cast<std::size_t>(m->nmocap);
  run.scratch.resize(nq + nmocap);
  const auto any_escaped = [&] {
    std::copy(d->qpos, d->qpos + nq, run.scratch.begin());
    std::copy(d->mocap_quat, d->mocap_quat + nmocap, run.scratch.begin() + static_cast<std::ptrdiff_t>(nq));
    mj_kinematics(m, d);
    for (const std::size_t i : watched) {
      if (!is_between_jaws(d, run.grasp, i)) return true;  // the run ends here: its state may keep the kinematics
    }
    std::copy(run.scratch.begin(), run.scratch.begin() + static_cast<std::ptrdiff_t>(nq), d->qpos);
    std::copy(run.scratch.begin() + static_cast<std::ptrdiff_t>(nq), run.scratch.end(), d->mocap_quat);
    return false;
  };
  const bool narrow_stop = narrow_window_s > 0.0;
  const auto narrow_steps = static_cast<std::size_t>(std::max(1.0, std::round(narrow_window_s / o.timestep_s)));
  std::size_t narrow_for = 0;  // steps since the gap went below narrow_gap_m and stayed
  for (std::size_t k = 0; k < max_steps; ++k) {
    step(run, m, kClosePhase);
    history.emplace_back(d->qpos[q_left_], d->qpos[q_right_]);
    if (narrow_stop) {
      narrow_for = gap(run) < narrow_gap_m ? narrow_for + 1 : 0;
      // a gap that is narrow because the jaws sink into objects is a broken simulation,
      // not a grasp that is not in a line: closing goes on until the health checks see it.
      if (narrow_for >= narrow_steps && deepest_contact(d) < kNarrowStopMaxDepth) {
        mj_kinematics(m, d);
        return CloseEnd::narrow;
      }
    }
    if (history.size() > window) {
      const auto& now = history.back();
      const auto& then = history[history.size() - 1 - window];
      if (std::abs(now.first - then.first) < limit && std::abs(now.second - then.second) < limit) {
        mj_kinematics(m, d);  // object poses at the end of the last step
        return CloseEnd::rest;
      }
    }
    if (!watched.empty() && (k + 1) % kEscapeTestSteps == 0 && any_escaped()) return CloseEnd::escaped;
  }
  throw Inconclusive(strprintf("the jaws did not come to rest within %.3g s", o.max_close_duration_s));
}

double MujocoWorld::gap(const Run& run) const {
  return scene_.gripper().opening_m - run.data->qpos[q_left_] - run.data->qpos[q_right_];
}

bool MujocoWorld::is_between_jaws(const mjData* d, const grasp::Grasp& g, std::size_t i) const {
  const model::Gripper& gr = scene_.gripper();
  const double left_face = 0.5 * gr.opening_m - d->qpos[q_left_];
  const double right_face = -0.5 * gr.opening_m + d->qpos[q_right_];
  const grasp::Quad closed = grasp::oriented_rectangle(
      geom::Vec2{g.x, g.y} + (0.5 * (left_face + right_face)) * geom::unit_from_angle(g.theta),
      geom::unit_from_angle(g.theta), 0.5 * (left_face - right_face), 0.5 * gr.plate_length_m);
  const geom::ConvexPolygon now =
      scene_.object(i).shape().footprint.transformed(pose_of(d, static_cast<std::size_t>(model_index_[i])));
  return geom::intersection_area(now.vertices(), grasp::ring(closed)) > grasp::kAreaTolerance;
}

std::string MujocoWorld::escaped(const Run& run, std::span<const std::size_t> group) const {
  for (const std::size_t i : group) {
    if (!is_between_jaws(run.data.get(), run.grasp, i)) return scene_.object(i).id();
  }
  return {};
}

std::vector<std::size_t> MujocoWorld::between_jaws(const Run& run, std::span<const std::size_t> group) const {
  std::vector<std::size_t> in;
  for (const std::size_t i : group) {
    if (is_between_jaws(run.data.get(), run.grasp, i)) in.push_back(i);
  }
  return in;
}

std::vector<double> MujocoWorld::heights(const Run& run) const {
  std::vector<double> z(simulated_.size());
  for (std::size_t k = 0; k < z.size(); ++k) z[k] = run.data->xipos[at(body_[k], 3, 2)];
  return z;
}

double MujocoWorld::lift(Run& run, const mjModel* lm, double height_m, double duration_s, double hold_s,
                         bool kinematic) const {
  mjData* d = run.data.get();
  const double start = d->time;
  const double dt = lm->opt.timestep;
  const auto steps = static_cast<std::size_t>(std::ceil((duration_s + hold_s) / dt));
  const double weight_compensation = d->qfrc_applied[v_lift_];
  for (std::size_t k = 0; k < steps; ++k) {
    if (kinematic) {
      // the profile's state at the step's start, and the force that gives the lift joint
      // the profile's acceleration through the step: the servo pulls nothing (its target
      // is where the joint is) and the joint's damping is cancelled.
      const double tau = std::min(1.0, (d->time - start) / duration_s);
      const double rate = tau < 1.0 ? 1.0 / duration_s : 0.0;
      const double speed = height_m * rate * tau * tau * (30.0 + tau * (-60.0 + 30.0 * tau));
      const double acceleration = height_m * rate * rate * tau * (60.0 + tau * (-180.0 + 120.0 * tau));
      d->qpos[q_lift_] = run.lift0 + height_m * minimum_jerk(tau);
      d->qvel[v_lift_] = speed;
      d->ctrl[a_lift_] = d->qpos[q_lift_];
      d->qfrc_applied[v_lift_] =
          weight_compensation + (kGripperMass + 2 * kJawMass) * acceleration + lm->dof_damping[v_lift_] * speed;
    } else {
      const double tau = std::min(1.0, (d->time + dt - start) / duration_s);
      // (written out rather than minimum_jerk(tau): the same rounding as ever, so verdicts
      // stay bit-identical.)
      d->ctrl[a_lift_] = run.lift0 + height_m * tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
    }
    step(run, lm, kLiftPhase);
  }
  if (kinematic) {
    d->qpos[q_lift_] = run.lift0 + height_m;  // where the profile ends: the objects' rise is judged against it
    d->qvel[v_lift_] = 0.0;
    d->qfrc_applied[v_lift_] = weight_compensation;
  }
  mj_kinematics(lm, d);
  const double rise = d->qpos[q_lift_] - run.lift0;
  if (rise < 0.8 * height_m) throw Inconclusive(strprintf("the gripper rose only %.2f mm", 1e3 * rise));
  return rise;
}

std::vector<std::size_t> MujocoWorld::risen(const Run& run, double rise_m, std::span<const double> z0) const {
  std::vector<std::size_t> up;
  for (std::size_t k = 0; k < simulated_.size(); ++k) {
    if (run.data->xipos[at(body_[k], 3, 2)] - z0[k] >= rise_m - options_.slip_tolerance_m) up.push_back(simulated_[k]);
  }
  return up;
}

void MujocoWorld::carry(Run& run, const mjModel* m, geom::Vec2 offset_W, double duration_s, double hold_s) const {
  if (a_carry_x_ < 0) throw std::logic_error("carry: the world has no carry joints");
  mjData* d = run.data.get();
  // the servos act along the base's axes, which are turned by the grasp's theta.
  const geom::Pose2 base{0.0, 0.0, run.grasp.theta};
  const geom::Vec2 from = base.inverse().rotate(run.carried_m);
  const geom::Vec2 to = base.inverse().rotate(run.carried_m + offset_W);
  const double start = d->time;
  const double dt = m->opt.timestep;
  const auto steps = static_cast<std::size_t>(std::ceil((duration_s + hold_s) / dt));
  for (std::size_t k = 0; k < steps; ++k) {
    const double s = minimum_jerk(std::min(1.0, (d->time + dt - start) / duration_s));
    const geom::Vec2 target = from + s * (to - from);
    d->ctrl[a_carry_x_] = target.x;
    d->ctrl[a_carry_y_] = target.y;
    step(run, m, kCarryPhase);
  }
  run.carried_m = run.carried_m + offset_W;
  mj_kinematics(m, d);
}

void MujocoWorld::wait(Run& run, const mjModel* m, double duration_s, const Phase& phase) const {
  const auto steps = static_cast<std::size_t>(std::ceil(duration_s / m->opt.timestep));
  for (std::size_t k = 0; k < steps; ++k) step(run, m, phase);
  mj_kinematics(m, run.data.get());
}

void MujocoWorld::store_final_state(Run& run) const {
  SimulationResult& r = *run.result;
  const mjData* d = run.data.get();
  r.final_poses.clear();
  r.final_tilt_rad.clear();
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    const int k = model_index_[i];
    r.final_poses.push_back(k < 0 ? scene_.object(i).pose() : pose_of(d, static_cast<std::size_t>(k)));
    // xmat row-major: element 8 is the z component of the body's z axis.
    r.final_tilt_rad.push_back(
        k < 0 ? 0.0 : std::acos(std::clamp(d->xmat[at(body_[static_cast<std::size_t>(k)], 9, 8)], -1.0, 1.0)));
  }
  r.sim_time_s = d->time;
}

void MujocoWorld::finish(Run& run) const {
  if (run.data) release(std::move(run.data));
}

}  // namespace mog::physics::detail
