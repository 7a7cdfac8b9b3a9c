// Accuracy of perception on frames of the paper's picking tables (sec. 7.4) whose truth
// is known: objects found and identified, centroid and footprint (Hausdorff) errors, the
// calibration of the reported pose sigmas, and the time per frame. Frames come from the
// CPU ray-caster of the tests (tests/perception/synthetic_frames), noisy, over camera
// heights, tilts, yaws, lights and table colours (docs/perception.md, "Measurements").
//
//   perception_accuracy [--tables N] [--first-seed S] [--variant NAME|all] [--expect]
//                       [--scatter] [--quiet]
//                       [--overlays DIR]   (each frame's estimate over its colour image, the truth in white)
//                       [--crop X Y W H]   (of the overlays, 4 times larger)
//                       [--errors FILE]    (per identified object: variant seed id dx dy dyaw sigma_xy sigma_theta confidence)
//                       [--sigma-scales KXY KTHETA] [--min-sigma-xy M] [--min-sigma-theta RAD]

#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "mog/experiments/paper_table.hpp"
#include "mog/experiments/perception_metrics.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "mog/io/library_json.hpp"
#include "mog/model/camera.hpp"
#include "mog/perception/overlay.hpp"
#include "mog/perception/perceive.hpp"
#include "mog/perception/shape_types.hpp"
#include "mog/physics/camera_renderer.hpp"
#include "synthetic_frames.hpp"

namespace {

using namespace mog;
constexpr double kDeg = std::numbers::pi / 180.0;

struct Variant {
  std::string name;
  double height_m = 0.85;
  double tilt_rad = 0.0;
  double yaw_rad = 0.0;
  model::Vec3 light{0.3, -0.25, 1.0};
  double ambient = 0.45;
  double diffuse = 0.55;
  model::Rgb table{200, 196, 188};
  bool distorted = false;
  /// the frame from MuJoCo's renderer (physics::CameraRenderer, this lighting preset)
  /// rather than the ray-caster
  std::string mujoco_lighting;
};

std::vector<Variant> variants() {
  std::vector<Variant> v;
  v.push_back({.name = "overhead-0.85"});
  v.push_back({.name = "low-0.75", .height_m = 0.75});
  v.push_back({.name = "high-0.95", .height_m = 0.95});
  v.push_back({.name = "tilt8-yaw30", .tilt_rad = 8.0 * kDeg, .yaw_rad = 30.0 * kDeg});
  v.push_back({.name = "dim-side-light", .light = {1.0, 0.2, 0.5}, .ambient = 0.25, .diffuse = 0.45});
  v.push_back({.name = "wood-table", .table = {150, 111, 70}});
  v.push_back({.name = "dark-table", .table = {60, 62, 66}});
  v.push_back({.name = "distorted", .distorted = true});
  v.push_back({.name = "mujoco-overhead", .mujoco_lighting = "overhead"});
  v.push_back({.name = "mujoco-window", .tilt_rad = 6.0 * kDeg, .yaw_rad = 20.0 * kDeg, .mujoco_lighting = "window"});
  v.push_back({.name = "mujoco-dim-0.95", .height_m = 0.95, .mujoco_lighting = "dim"});
  v.push_back({.name = "mujoco-flat-0.75", .height_m = 0.75, .distorted = true, .mujoco_lighting = "flat"});
  return v;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), q * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }
}

// A 4x crop of the overlay around a table point, for a look at a failure.
void failure_crop(const std::string& dir, const std::string& name, const model::RgbdFrame& frame,
                  const perception::Perception& p, const model::Scene& truth, geom::Vec2 at) {
  if (dir.empty()) return;
  const model::Vec3 c = model::transform_point(model::inverse_rigid(p.plane.table_from_camera), {at.x, at.y, 0.0});
  const auto uv = model::project(frame.camera, c);
  perception::OverlayOptions o;
  o.scale = 4;
  o.crop_x = static_cast<int>(uv[0]) - 50;
  o.crop_y = static_cast<int>(uv[1]) - 40;
  o.crop_width = 100;
  o.crop_height = 80;
  write_file(dir + "/" + name + ".png", perception::overlay_png(frame, p, &truth, o));
}

struct Totals {
  std::size_t objects = 0, found = 0, identified = 0, false_positives = 0, frames = 0;
  std::vector<double> centroid, haus, time;
  std::size_t axis_n = 0, axis_in2 = 0, theta_n = 0, theta_in2 = 0;
};

void run_variant(const Variant& var, std::size_t tables, std::uint64_t first_seed, bool expect, bool scatter,
                 bool quiet, const perception::PerceptionOptions& popt, std::FILE* errors, const std::string& overlay_dir, const perception::OverlayOptions& overlay, Totals& all) {
  const model::ObjectLibrary& lib = io::builtin_library();
  const std::vector<perception::ShapeType> types = perception::shape_types(lib.shapes());
  std::unique_ptr<physics::CameraRenderer> renderer;
  Totals t;
  for (std::size_t k = 0; k < tables; ++k) {
    const std::uint64_t seed = first_seed + k;
    experiments::PaperTableOptions po;
    if (scatter) po.layout = experiments::ClusterLayout::scatter;
    const model::Scene truth = experiments::paper_table(lib, seed, po);
    model::CameraModel cam = model::tilted(model::overhead_camera(var.height_m), var.tilt_rad, var.yaw_rad);
    if (var.distorted) cam.D = {0.08, -0.15, 0.0005, -0.0008, 0.05};
    perception::testing::SyntheticOptions so;
    so.noise = true;
    so.seed = seed * 7919 + 13;
    so.light_direction = var.light;
    so.ambient = var.ambient;
    so.diffuse = var.diffuse;
    so.table_color = var.table;
    model::RgbdFrame frame;
    if (var.mujoco_lighting.empty()) {
      frame = perception::testing::render_synthetic(truth, cam, so);
    } else {
      if (!renderer) {
        physics::CameraRenderOptions ro;
        ro.lighting = *physics::lighting_preset(var.mujoco_lighting);
        renderer = std::make_unique<physics::CameraRenderer>(ro);
      }
      frame = renderer->render(truth, cam, so.seed);
    }
    // processor time of this (single-threaded) process: the machine may be shared
    const std::clock_t c0 = std::clock();
    const perception::PerceptionResult r = perception::perceive(frame, lib, popt, expect ? &truth : nullptr);
    t.time.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    ++t.frames;
    if (!quiet) {
      std::printf("  seed %llu: points %.3f s, grid %.3f s, search %.3f s, refinement %.3f s, total %.3f s\n",
                  static_cast<unsigned long long>(seed), r.timings.points_s, r.timings.grid_s, r.timings.identification_s,
                  r.timings.refinement_s, r.timings.total_s);
    }
    if (!overlay_dir.empty()) {
      const std::vector<std::uint8_t> png = perception::overlay_png(frame, r.perception, &truth, overlay);
      const std::string path = overlay_dir + "/" + var.name + "-" + std::to_string(seed) + ".png";
      write_file(path, png);
    }
    const model::Scene& est = r.perception.scene;
    const experiments::SceneMatch match = experiments::match_scenes(truth, est);
    for (const experiments::ObjectMatch& m : match.objects) {
      const model::SceneObject& o = truth.object(m.truth);
      ++t.objects;
      if (!m.estimate) {
        if (!quiet) std::printf("  seed %llu: %s not found\n", static_cast<unsigned long long>(seed), o.id().c_str());
        failure_crop(overlay_dir, var.name + "-" + std::to_string(seed) + "-" + o.id() + "-missed", frame, r.perception,
                     truth, o.footprint().centroid());
        continue;
      }
      ++t.found;
      const model::SceneObject& e = est.object(*m.estimate);
      if (!m.identified) {
        if (!quiet) {
          std::printf("  seed %llu: %s taken for %s\n", static_cast<unsigned long long>(seed), o.id().c_str(),
                      e.shape().name.c_str());
        }
        failure_crop(overlay_dir, var.name + "-" + std::to_string(seed) + "-" + o.id() + "-as-" + e.shape().name, frame,
                     r.perception, truth, o.footprint().centroid());
        continue;
      }
      ++t.identified;
      if (errors != nullptr) {
        std::fprintf(errors, "%s %llu %s %.6g %.6g %.6g %.6g %.6g %.4f\n", var.name.c_str(),
                     static_cast<unsigned long long>(seed), o.id().c_str(), m.dx_m, m.dy_m,
                     std::remainder(e.pose().theta - o.pose().theta,
                                    types[perception::find_type(types, o.shape().name)].period_rad()),
                     m.sigma->xy_m, m.sigma->theta_rad, *e.confidence());
      }
      t.centroid.push_back(m.centroid_error_m);
      t.haus.push_back(m.hausdorff_m);
      const model::PoseSigma s = *m.sigma;
      t.axis_n += 2;
      t.axis_in2 += (std::abs(m.dx_m) <= 2.0 * s.xy_m ? 1u : 0u) + (std::abs(m.dy_m) <= 2.0 * s.xy_m ? 1u : 0u);
      // the yaw error modulo the symmetry the camera can see (the hexagons are within
      // 0.3 mm of regular: perception::kPerceivedSymmetryTolerance)
      const double period = types[perception::find_type(types, o.shape().name)].period_rad();
      const double yaw = std::remainder(e.pose().theta - o.pose().theta, period);
      ++t.theta_n;
      t.theta_in2 += std::abs(yaw) <= 2.0 * s.theta_rad ? 1u : 0u;
      if (!quiet && m.centroid_error_m > 0.003) {
        std::printf("  seed %llu: %s off by %.1f mm (sigma %.1f mm)\n", static_cast<unsigned long long>(seed),
                    o.id().c_str(), 1e3 * m.centroid_error_m, 1e3 * s.xy_m);
      }
    }
    t.false_positives += match.spurious.size();
  }
  auto pct = [](std::size_t a, std::size_t b) { return b > 0 ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  std::printf("%-16s frames %3zu objects %4zu found %6.2f %% identified %6.2f %% false %3zu | centroid mm median %.2f p95 %.2f | "
              "hausdorff mm median %.2f p95 %.2f | within 2 sigma xy %.1f %% theta %.1f %% | cpu s median %.3f p95 %.3f\n",
              var.name.c_str(), t.frames, t.objects, pct(t.found, t.objects), pct(t.identified, t.objects), t.false_positives,
              1e3 * percentile(t.centroid, 0.5), 1e3 * percentile(t.centroid, 0.95), 1e3 * percentile(t.haus, 0.5),
              1e3 * percentile(t.haus, 0.95), pct(t.axis_in2, t.axis_n), pct(t.theta_in2, t.theta_n),
              percentile(t.time, 0.5), percentile(t.time, 0.95));
  std::fflush(stdout);
  all.objects += t.objects;
  all.found += t.found;
  all.identified += t.identified;
  all.false_positives += t.false_positives;
  all.frames += t.frames;
  all.centroid.insert(all.centroid.end(), t.centroid.begin(), t.centroid.end());
  all.haus.insert(all.haus.end(), t.haus.begin(), t.haus.end());
  all.time.insert(all.time.end(), t.time.begin(), t.time.end());
  all.axis_n += t.axis_n;
  all.axis_in2 += t.axis_in2;
  all.theta_n += t.theta_n;
  all.theta_in2 += t.theta_in2;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t tables = 10;
  std::uint64_t first_seed = 1;
  std::string which = "all";
  bool expect = false, scatter = false, quiet = false;
  std::string overlay_dir;
  perception::OverlayOptions overlay;
  perception::PerceptionOptions popt;
  std::FILE* errors = nullptr;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--tables" && i + 1 < argc) {
      tables = std::stoul(argv[++i]);
    } else if (a == "--first-seed" && i + 1 < argc) {
      first_seed = std::stoull(argv[++i]);
    } else if (a == "--variant" && i + 1 < argc) {
      which = argv[++i];
    } else if (a == "--expect") {
      expect = true;
    } else if (a == "--scatter") {
      scatter = true;
    } else if (a == "--overlays" && i + 1 < argc) {
      overlay_dir = argv[++i];
    } else if (a == "--crop" && i + 4 < argc) {
      overlay.crop_x = std::stoi(argv[++i]);
      overlay.crop_y = std::stoi(argv[++i]);
      overlay.crop_width = std::stoi(argv[++i]);
      overlay.crop_height = std::stoi(argv[++i]);
      overlay.scale = 4;
    } else if (a == "--sigma-scales" && i + 2 < argc) {
      popt.sigma_xy_scale = std::stod(argv[++i]);
      popt.sigma_theta_scale = std::stod(argv[++i]);
    } else if (a == "--min-sigma-xy" && i + 1 < argc) {
      popt.min_sigma_xy_m = std::stod(argv[++i]);
    } else if (a == "--min-sigma-theta" && i + 1 < argc) {
      popt.min_sigma_theta_rad = std::stod(argv[++i]);
    } else if (a == "--errors" && i + 1 < argc) {
      errors = std::fopen(argv[++i], "w");
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      std::fprintf(stderr, "usage: perception_accuracy [--tables N] [--first-seed S] [--variant NAME|all] [--expect] [--scatter] [--quiet]\n");
      return 2;
    }
  }
  Totals all;
  bool any = false;
  for (const Variant& v : variants()) {
    if (which != "all" && which != v.name) continue;
    any = true;
    run_variant(v, tables, first_seed, expect, scatter, quiet, popt, errors, overlay_dir, overlay, all);
  }
  if (!any) {
    std::fprintf(stderr, "unknown variant %s\n", which.c_str());
    return 2;
  }
  Variant total{.name = "all"};
  (void)total;
  auto pct = [](std::size_t a, std::size_t b) { return b > 0 ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  std::printf("%-16s frames %3zu objects %4zu found %6.2f %% identified %6.2f %% false %3zu | centroid mm median %.2f p95 %.2f | "
              "hausdorff mm median %.2f p95 %.2f | within 2 sigma xy %.1f %% theta %.1f %% | cpu s median %.3f p95 %.3f\n",
              "all", all.frames, all.objects, pct(all.found, all.objects), pct(all.identified, all.objects),
              all.false_positives, 1e3 * percentile(all.centroid, 0.5), 1e3 * percentile(all.centroid, 0.95),
              1e3 * percentile(all.haus, 0.5), 1e3 * percentile(all.haus, 0.95), pct(all.axis_in2, all.axis_n),
              pct(all.theta_in2, all.theta_n), percentile(all.time, 0.5), percentile(all.time, 0.95));
  if (errors != nullptr) std::fclose(errors);
  return 0;
}
