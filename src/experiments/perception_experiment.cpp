#include "mog/experiments/perception_experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "mog/experiments/perception_metrics.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/rgbd_camera_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/rng.hpp"
#include "mog/perception/perceive.hpp"
#include "mog/physics/camera_renderer.hpp"
#include "mog/viz/bar_chart.hpp"

namespace mog::experiments {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kDegree = std::numbers::pi / 180.0;

// the table colours of varied views: laminate, light wood, white, dark grey, sage.
constexpr const char* kTableColors[] = {"#d8d2c4", "#b08a5f", "#f2f2f2", "#3c3c3c", "#a9b8a0"};

struct View {
  pick::RgbdCameraOptions camera;
  io::Json description;
};

View view_of(const PerceptionExperimentOptions& o, std::size_t table) {
  View v{o.camera, io::Json::object()};
  if (o.views == CameraViews::fixed) {
    v.description = {{"kind", "fixed"}};
    return v;
  }
  model::Rng rng((o.seed + table) ^ 0xc3a5c85c97cb3127ull);
  const double height = rng.uniform(0.75, 0.95);
  const double tilt = rng.uniform(0.0, 8.0 * kDegree);
  const double yaw = rng.uniform(-std::numbers::pi, std::numbers::pi);
  const auto presets = physics::lighting_preset_names();
  const std::string_view lighting = presets[table % presets.size()];
  const char* table_color = kTableColors[(table / presets.size() + table) % std::size(kTableColors)];
  v.camera.camera = model::tilted(model::overhead_camera(height), tilt, yaw);
  v.camera.render.lighting = *physics::lighting_preset(lighting);
  v.camera.render.table_color = *model::parse_color(table_color);
  v.description = {{"kind", "varied"},     {"height", height}, {"tilt_rad", tilt}, {"yaw_rad", yaw},
                   {"lighting", lighting}, {"table_color", table_color}};
  return v;
}

// true when a corner of the prism projects outside the image.
bool cut_by_border(const model::SceneObject& o, const model::CameraModel& c) {
  const model::Transform3 X_CT = model::inverse_rigid(c.table_from_camera);
  for (const double z : {0.0, o.shape().height_m}) {
    for (const geom::Vec2& p : o.footprint().vertices()) {
      const model::Vec3 q = model::transform_point(X_CT, {p.x, p.y, z});
      if (q.z <= 0.0) return true;
      const auto uv = model::project(c, q);
      if (uv[0] < -0.5 || uv[1] < -0.5 || uv[0] > c.width - 0.5 || uv[1] > c.height - 0.5) return true;
    }
  }
  return false;
}

io::Json record_to_json(const PerceptionTableRecord& r) {
  io::Json objects = io::Json::array();
  for (const PerceptionObjectRecord& o : r.objects) {
    objects.push_back({{"id", o.id},
                       {"found", o.found},
                       {"identified", o.identified},
                       {"border", o.border},
                       {"dx", o.dx_m},
                       {"dy", o.dy_m},
                       {"centroid_error", o.centroid_error_m},
                       {"yaw_error", o.yaw_error_rad},
                       {"hausdorff", o.hausdorff_m},
                       {"sigma", io::Json::array({o.sigma_xy_m, o.sigma_theta_rad})},
                       {"confidence", o.confidence}});
  }
  return {{"table", r.table},
          {"view", r.view},
          {"estimates", r.estimates},
          {"spurious", r.spurious},
          {"unexplained_share", r.unexplained_share},
          {"render_time_s", r.render_s},
          {"perception_time_s", r.perceive_s},
          {"objects", std::move(objects)}};
}

PerceptionTableRecord record_from_json(const io::Json& j, const std::string& path) {
  PerceptionTableRecord r;
  io::require_object(j, path);
  const auto size = [&](const io::Json& obj, const char* key, const std::string& p) {
    return static_cast<std::size_t>(io::require_uint(io::require_field(obj, key, p), io::path_key(p, key)));
  };
  const auto number = [&](const io::Json& obj, const char* key, const std::string& p) {
    return io::require_number(io::require_field(obj, key, p), io::path_key(p, key));
  };
  const auto flag = [&](const io::Json& obj, const char* key, const std::string& p) {
    return io::require_bool(io::require_field(obj, key, p), io::path_key(p, key));
  };
  r.table = size(j, "table", path);
  r.view = io::require_field(j, "view", path);
  r.estimates = size(j, "estimates", path);
  r.spurious = size(j, "spurious", path);
  r.unexplained_share = number(j, "unexplained_share", path);
  r.render_s = number(j, "render_time_s", path);
  r.perceive_s = number(j, "perception_time_s", path);
  const std::string op = io::path_key(path, "objects");
  const io::Json& objects = io::require_array(io::require_field(j, "objects", path), op);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string p = io::path_index(op, i);
    const io::Json& o = objects[i];
    PerceptionObjectRecord x;
    x.id = io::require_string(io::require_field(o, "id", p), io::path_key(p, "id"));
    using R = PerceptionObjectRecord;
    for (const auto& [key, field] : {std::pair{"found", &R::found}, std::pair{"identified", &R::identified},
                                     std::pair{"border", &R::border}}) {
      x.*field = flag(o, key, p);
    }
    for (const auto& [key, field] : {std::pair{"dx", &R::dx_m}, std::pair{"dy", &R::dy_m},
                                     std::pair{"centroid_error", &R::centroid_error_m},
                                     std::pair{"yaw_error", &R::yaw_error_rad}, std::pair{"hausdorff", &R::hausdorff_m}}) {
      x.*field = number(o, key, p);
    }
    const std::string sp = io::path_key(p, "sigma");
    const io::Json& sigma = io::require_array(io::require_field(o, "sigma", p), sp);
    if (sigma.size() != 2) throw InputError({}, sp, "must be [xy, theta], got " + io::brief(sigma));
    x.sigma_xy_m = io::require_number(sigma[0], io::path_index(sp, 0));
    x.sigma_theta_rad = io::require_number(sigma[1], io::path_index(sp, 1));
    x.confidence = number(o, "confidence", p);
    r.objects.push_back(std::move(x));
  }
  return r;
}

PerceptionTableRecord run_table(const PerceptionExperimentOptions& o, const model::ObjectLibrary& library, std::size_t k) {
  const model::Scene truth = paper_table(library, o.seed + k, o.table);
  const View view = view_of(o, k);
  PerceptionTableRecord r;
  r.table = k;
  r.view = view.description;
  physics::CameraRenderer renderer(view.camera.render);
  const auto t0 = Clock::now();
  const model::RgbdFrame frame = renderer.render(truth, view.camera.camera, o.seed + k);
  r.render_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const perception::Perceiver perceiver(view.camera.camera, library, view.camera.perception);
  const auto t1 = Clock::now();
  const perception::PerceptionResult p = perceiver.perceive(frame, o.expect ? &truth : nullptr);
  r.perceive_s = std::chrono::duration<double>(Clock::now() - t1).count();
  const model::Scene& seen = p.perception.scene;
  const SceneMatch m = match_scenes(truth, seen);
  r.estimates = seen.size();
  r.spurious = m.spurious.size();
  r.unexplained_share = p.perception.unexplained.share;
  for (const ObjectMatch& om : m.objects) {
    PerceptionObjectRecord x;
    x.id = truth.object(om.truth).id();
    x.found = om.estimate.has_value();
    x.identified = om.identified;
    x.border = cut_by_border(truth.object(om.truth), view.camera.camera);
    x.dx_m = om.dx_m;
    x.dy_m = om.dy_m;
    x.centroid_error_m = om.centroid_error_m;
    x.yaw_error_rad = om.yaw_error_rad;
    x.hausdorff_m = om.hausdorff_m;
    if (om.estimate) {
      const model::SceneObject& e = seen.object(*om.estimate);
      if (e.pose_sigma()) {
        x.sigma_xy_m = e.pose_sigma()->xy_m;
        x.sigma_theta_rad = e.pose_sigma()->theta_rad;
      }
      x.confidence = e.confidence().value_or(0.0);
    }
    r.objects.push_back(std::move(x));
  }
  return r;
}

// nearest-rank percentile of sorted samples.
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

}  // namespace

io::Json perception_experiment_options_to_json(const PerceptionExperimentOptions& o, const model::ObjectLibrary& library) {
  return {{"tables", o.tables},
          {"seed", o.seed},
          {"table", {{"objects", o.table.objects}, {"layout", std::string(to_string(o.table.layout))}}},
          {"views", o.views == CameraViews::fixed ? "fixed" : "varied"},
          {"camera", io::rgbd_camera_options_to_json(o.camera)},
          {"expect", o.expect},
          {"library", io::library_fingerprint(library)}};
}

SceneExperiment perception_scene_experiment(const PerceptionExperimentOptions& o, const model::ObjectLibrary& library) {
  SceneExperiment e;
  e.name = "perception";
  e.options = perception_experiment_options_to_json(o, library);
  e.scenes = o.tables;
  e.run_scene = [o, library](std::size_t table) { return record_to_json(run_table(o, library, table)); };
  return e;
}

std::vector<PerceptionTableRecord> perception_records(std::span<const SceneRecords> scenes) {
  std::vector<PerceptionTableRecord> out;
  for (const SceneRecords& s : scenes) out.push_back(record_from_json(s.records, "scene " + std::to_string(s.scene) + ".records"));
  return out;
}

PerceptionSummary perception_summary(std::span<const PerceptionTableRecord> records) {
  PerceptionSummary s;
  std::size_t found = 0, identified = 0, border_found = 0, xy_in = 0, xy_n = 0, th_in = 0, th_n = 0;
  std::vector<double> centroid, yaw, hausdorff, perceive, render;
  for (const PerceptionTableRecord& r : records) {
    ++s.tables;
    s.estimates += r.estimates;
    perceive.push_back(r.perceive_s);
    render.push_back(r.render_s);
    for (const PerceptionObjectRecord& o : r.objects) {
      ++s.objects;
      found += o.found ? 1u : 0u;
      if (o.border) {
        ++s.border_objects;
        border_found += o.found ? 1u : 0u;
      }
      if (!o.identified) continue;
      ++identified;
      centroid.push_back(o.centroid_error_m);
      yaw.push_back(std::abs(o.yaw_error_rad));
      hausdorff.push_back(o.hausdorff_m);
      if (o.sigma_xy_m > 0.0) {
        xy_n += 2;
        xy_in += (std::abs(o.dx_m) <= 2.0 * o.sigma_xy_m ? 1u : 0u) + (std::abs(o.dy_m) <= 2.0 * o.sigma_xy_m ? 1u : 0u);
      }
      if (o.sigma_theta_rad > 0.0) {
        ++th_n;
        th_in += std::abs(o.yaw_error_rad) <= 2.0 * o.sigma_theta_rad ? 1u : 0u;
      }
    }
  }
  std::size_t spurious = 0;
  for (const PerceptionTableRecord& r : records) spurious += r.spurious;
  s.found_percent = 100.0 * share(found, s.objects);
  s.identified_percent = 100.0 * share(identified, s.objects);
  s.spurious_percent = 100.0 * share(spurious, s.estimates);
  s.centroid_median_m = percentile(centroid, 0.5);
  s.centroid_p95_m = percentile(centroid, 0.95);
  s.yaw_median_rad = percentile(yaw, 0.5);
  s.yaw_p95_rad = percentile(yaw, 0.95);
  s.hausdorff_median_m = percentile(hausdorff, 0.5);
  s.hausdorff_p95_m = percentile(hausdorff, 0.95);
  s.xy_within_2sigma_percent = 100.0 * share(xy_in, xy_n);
  s.theta_within_2sigma_percent = 100.0 * share(th_in, th_n);
  s.border_found_percent = 100.0 * share(border_found, s.border_objects);
  s.perceive_s = summarize(perceive);
  s.render_s = summarize(render);
  return s;
}

io::Json perception_summary_to_json(const PerceptionSummary& s, const io::Json& options) {
  const auto time = [](const Summary& t) { return io::Json{{"mean", t.mean}, {"median", t.median}, {"max", t.max}}; };
  return {{"experiment", "perception"},
          {"options", options},
          {"tables", s.tables},
          {"objects", s.objects},
          {"estimates", s.estimates},
          {"found_percent", s.found_percent},
          {"identified_percent", s.identified_percent},
          {"spurious_percent", s.spurious_percent},
          {"centroid_error_mm", {{"median", 1e3 * s.centroid_median_m}, {"p95", 1e3 * s.centroid_p95_m}}},
          {"yaw_error_deg", {{"median", s.yaw_median_rad / kDegree}, {"p95", s.yaw_p95_rad / kDegree}}},
          {"hausdorff_mm", {{"median", 1e3 * s.hausdorff_median_m}, {"p95", 1e3 * s.hausdorff_p95_m}}},
          {"calibration", {{"xy_within_2sigma_percent", s.xy_within_2sigma_percent},
                           {"theta_within_2sigma_percent", s.theta_within_2sigma_percent},
                           {"gaussian_percent", 95.45}}},
          {"border", {{"objects", s.border_objects}, {"found_percent", s.border_found_percent}}},
          {"perception_time_s", time(s.perceive_s)},
          {"render_time_s", time(s.render_s)}};
}

std::string perception_to_csv(std::span<const PerceptionTableRecord> records) {
  std::string csv =
      "table,id,found,identified,border,dx_m,dy_m,centroid_error_m,yaw_error_rad,hausdorff_m,sigma_xy_m,sigma_theta_rad,"
      "confidence\n";
  char line[512];
  for (const PerceptionTableRecord& r : records) {
    for (const PerceptionObjectRecord& o : r.objects) {
      std::snprintf(line, sizeof line, "%zu,%s,%d,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g\n", r.table, o.id.c_str(),
                    o.found ? 1 : 0, o.identified ? 1 : 0, o.border ? 1 : 0, o.dx_m, o.dy_m, o.centroid_error_m,
                    o.yaw_error_rad, o.hausdorff_m, o.sigma_xy_m, o.sigma_theta_rad, o.confidence);
      csv += line;
    }
  }
  return csv;
}

std::string perception_plot_svg(std::span<const PerceptionTableRecord> records) {
  // shares of the identified objects per error bin (mm)
  const std::vector<double> edges{0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 1e9};
  const std::vector<std::string> labels{"<0.25", "0.25-0.5", "0.5-1", "1-1.5", "1.5-2", "2-3", "3-4", ">4"};
  std::vector<double> centroid(edges.size(), 0.0), hausdorff(edges.size(), 0.0);
  double n = 0.0;
  const auto bin = [&](double mm) {
    return static_cast<std::size_t>(std::lower_bound(edges.begin(), edges.end(), mm) - edges.begin());
  };
  for (const PerceptionTableRecord& r : records) {
    for (const PerceptionObjectRecord& o : r.objects) {
      if (!o.identified) continue;
      n += 1.0;
      centroid[std::min(bin(1e3 * o.centroid_error_m), edges.size() - 1)] += 1.0;
      hausdorff[std::min(bin(1e3 * o.hausdorff_m), edges.size() - 1)] += 1.0;
    }
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    centroid[i] = n > 0.0 ? 100.0 * centroid[i] / n : 0.0;
    hausdorff[i] = n > 0.0 ? 100.0 * hausdorff[i] / n : 0.0;
  }
  viz::BarChart chart;
  chart.title = "Perception: pose error of the identified objects";
  chart.y_label = "% of objects";
  chart.groups = labels;
  chart.series = {{"centroid (mm)", "#4e79a7", centroid, {}}, {"Hausdorff (mm)", "#f28e2b", hausdorff, {}}};
  return viz::render_bar_chart_svg(chart, 720.0, 380.0);
}

}  // namespace mog::experiments
