#include "mog/pick/cell_observer.hpp"

#include <chrono>
#include <map>
#include <optional>

#include "mog/model/input_error.hpp"
#include "mog/model/object_shape.hpp"
#include "mog/perception/overlay.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace mog::pick {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// the shapes of the table's objects: what perception looks for (inline shapes get a name).
model::ObjectLibrary library_of(const model::Scene& table) {
  model::ObjectLibrary lib;
  for (const model::SceneObject& o : table.objects()) {
    model::ObjectShape s = o.shape();
    if (s.name.empty()) s.name = "inline:" + o.id();
    if (lib.find(s.name) == nullptr) lib.add(std::move(s));
  }
  return lib;
}

// the objects on the table, at their last observed poses where seen; their poses only
// hand out ids. Where those poses cannot make a valid scene, the true ones do.
model::Scene expected_objects(const model::Scene& truth, const model::Scene* previous) {
  if (previous == nullptr) return truth;
  std::vector<model::SceneObject> objects;
  objects.reserve(truth.size());
  for (const model::SceneObject& o : truth.objects()) {
    const auto seen = previous->find(o.id());
    objects.push_back(seen ? o.with_pose(previous->object(*seen).pose()) : o);
  }
  try {
    return model::resolve_observation(std::move(objects), truth.gripper()).scene;
  } catch (const InputError&) {
    return truth;
  }
}

}  // namespace

struct CellObserver::Impl {
  CameraOptions options;
  model::Rng noise_rng;
  model::Rng frame_rng;
  std::unique_ptr<physics::CameraRenderer> renderer;
  std::unique_ptr<perception::Perceiver> perceiver;

  Impl(const CameraOptions& o, const model::Scene& table, std::uint64_t seed)
      : options(o), noise_rng(seed), frame_rng(seed ^ 0x6a09e667f3bcc909ull) {
    if (o.kind != CameraKind::rgbd) return;
    model::validate_camera(o.rgbd.camera, "camera");
    renderer = std::make_unique<physics::CameraRenderer>(o.rgbd.render);
    perceiver = std::make_unique<perception::Perceiver>(o.rgbd.camera, library_of(table), o.rgbd.perception);
  }
};

CellObserver::CellObserver(const CameraOptions& options, const model::Scene& table, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(options, table, seed)) {}

CellObserver::~CellObserver() = default;

CellObservation CellObserver::observe(const model::Scene& truth, const model::Scene* previous, bool record) {
  Impl& m = *impl_;
  if (m.options.kind == CameraKind::pose_noise) {
    return {observe_poses(truth, m.options, m.noise_rng), std::nullopt, std::nullopt, {}};
  }
  const std::uint64_t frame_seed = m.frame_rng.next();
  const auto t0 = Clock::now();
  model::RgbdFrame frame = m.renderer->render(truth, m.options.rgbd.camera, frame_seed);
  PerceptionReport report;
  report.render_s = seconds_since(t0);
  const model::Scene expected = expected_objects(truth, previous);
  const auto t1 = Clock::now();
  const perception::PerceptionResult r = m.perceiver->perceive(frame, &expected);
  report.perceive_s = seconds_since(t1);
  const perception::Perception& p = r.perception;
  report.found = p.scene.size();
  report.missing = p.missing;
  report.unexpected = p.unexpected;
  report.unexplained_share = p.unexplained.share;
  CellObservation out{{p.scene, {}, {}, 0.0, 0}, report, std::nullopt, {}};
  if (record) {
    out.overlay_png = perception::overlay_png(frame, p, &truth);
    out.frame = std::move(frame);
  }
  return out;
}

model::PoseSigma CellObserver::change_tolerance() const {
  return pick::change_tolerance(impl_->options);
}

}  // namespace mog::pick
