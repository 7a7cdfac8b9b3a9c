#include "mog/experiments/paper_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "mog/experiments/protocol.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "mog/model/enum_names.hpp"
#include "mog/model/pose_noise.hpp"
#include "mog/model/rng.hpp"

namespace mog::experiments {

namespace {

constexpr std::array<model::EnumName<ClusterLayout>, 3> kLayoutNames{
    {{ClusterLayout::rows, "rows"}, {ClusterLayout::scatter, "scatter"}, {ClusterLayout::mixed, "mixed"}}};

}  // namespace

std::string_view to_string(ClusterLayout layout) { return model::name_of(kLayoutNames, layout); }

std::optional<ClusterLayout> parse_cluster_layout(std::string_view text) { return model::value_of(kLayoutNames, text); }

std::string cluster_layout_names() { return model::names_of(kLayoutNames); }

std::vector<const model::ObjectShape*> paper_table_shapes(const model::ObjectLibrary& library) {
  std::vector<const model::ObjectShape*> shapes;
  for (const model::ObjectShape& s : library.shapes()) {
    const bool paper = s.object_class == "t1" || s.object_class == "t2" || s.object_class == "t3";
    if (paper && s.name != kPaperTableOmittedShape) shapes.push_back(&s);
  }
  if (shapes.size() < 33) {
    throw std::runtime_error("the object library holds " + std::to_string(shapes.size()) +
                             " of the paper's 33 table objects");
  }
  shapes.resize(33);
  return shapes;
}

namespace {

// the protocol's jitter across a row and yaw about the row's (sec. 7.2).
constexpr double kRowJitter = 0.015;
constexpr double kRowYaw = std::numbers::pi / 10.0;

bool inside(const geom::ConvexPolygon& p, double half_x, double half_y) {
  return std::all_of(p.vertices().begin(), p.vertices().end(),
                     [&](geom::Vec2 v) { return std::abs(v.x) <= half_x && std::abs(v.y) <= half_y; });
}

}  // namespace

model::Scene paper_table(const model::ObjectLibrary& library, std::uint64_t seed, const PaperTableOptions& o,
                         const model::Gripper& gripper) {
  const bool ok = o.objects >= 1 && o.objects <= 33 && std::isfinite(o.area_size_x_m) && o.area_size_x_m > 0.05 &&
                  std::isfinite(o.area_size_y_m) && o.area_size_y_m > 0.05 && std::isfinite(o.cluster_spread_m) &&
                  o.cluster_spread_m >= 0.0 && std::isfinite(o.cluster_separation_m) && o.cluster_separation_m >= 0.0 &&
                  std::isfinite(o.yaw_spread_rad) && o.yaw_spread_rad >= 0.0 &&
                  o.yaw_spread_rad <= std::numbers::pi && std::isfinite(o.min_gap_m) && o.min_gap_m >= 0.0 && o.max_draws >= 1 && o.clusters <= o.objects;
  if (!ok) throw std::invalid_argument("PaperTableOptions: object count, sizes or spreads out of range");
  model::Rng rng(seed);
  std::vector<const model::ObjectShape*> shapes = paper_table_shapes(library);
  rng.shuffle(std::span<const model::ObjectShape*>(shapes));
  shapes.resize(o.objects);

  const double hx = 0.5 * o.area_size_x_m;
  const double hy = 0.5 * o.area_size_y_m;
  const std::size_t k = o.clusters > 0 ? o.clusters
                                       : std::max<std::size_t>(1, static_cast<std::size_t>(
                                                                      std::lround(static_cast<double>(o.objects) / 4.5)));
  // cluster centres uniform in the area, kept apart by rejection (bounded: then anywhere).
  std::vector<geom::Vec2> centres;
  const double margin = 0.03;  // centres keep a cluster's first objects inside the area
  for (std::size_t c = 0; c < k; ++c) {
    geom::Vec2 best{};
    for (std::size_t t = 0; t < 1000; ++t) {
      best = {rng.uniform(-hx + margin, hx - margin), rng.uniform(-hy + margin, hy - margin)};
      const bool apart = std::all_of(centres.begin(), centres.end(),
                                     [&](geom::Vec2 q) { return geom::norm(q - best) >= o.cluster_separation_m; });
      if (apart) break;
    }
    centres.push_back(best);
  }
  std::vector<double> yaws(k);
  for (double& y : yaws) y = rng.uniform(-std::numbers::pi, std::numbers::pi);
  // which clusters are rows (drawn only for mixed: the other layouts' draws stay as they were).
  std::vector<bool> as_row(k, o.layout == ClusterLayout::rows);
  if (o.layout == ClusterLayout::mixed) {
    std::vector<std::size_t> order(k);
    for (std::size_t c = 0; c < k; ++c) order[c] = c;
    rng.shuffle(std::span<std::size_t>(order));
    const auto rows = static_cast<std::size_t>(std::lround(o.row_share * static_cast<double>(k)));
    for (std::size_t r = 0; r < std::min(rows, k); ++r) as_row[order[r]] = true;
  }

  // rows: each object's offset along its cluster's row, from the spacing widths of the
  // objects before it in the row, the row centred on the cluster's centre.
  std::vector<double> row_offset(shapes.size(), 0.0);
  for (std::size_t c = 0; c < k; ++c) {
    double along = 0.0;
    std::vector<std::size_t> members;
    for (std::size_t i = c; i < shapes.size(); i += k) {
      if (!members.empty()) along += o.min_gap_m + shapes[members.back()]->spacing_width_m + shapes[i]->spacing_width_m;
      row_offset[i] = along;
      members.push_back(i);
    }
    for (const std::size_t i : members) row_offset[i] -= 0.5 * along;
  }

  std::vector<model::SceneObject> placed;
  const auto fits = [&](const model::SceneObject& candidate) {
    return inside(candidate.footprint(), hx, hy) &&
           std::all_of(placed.begin(), placed.end(), [&](const model::SceneObject& other) {
             return geom::distance(other.footprint().vertices(), candidate.footprint().vertices()) >= o.min_gap_m;
           });
  };
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const model::ObjectShape& shape = *shapes[i];
    bool done = false;
    if (as_row[i % k]) {
      // in its row: along the row's axis (the objects' y), jittered across it.
      const double row_yaw = yaws[i % k];
      const geom::Pose2 row{centres[i % k].x, centres[i % k].y, row_yaw};
      for (std::size_t t = 0; t < o.max_draws && !done; ++t) {
        const geom::Vec2 p = row.apply({rng.uniform(-kRowJitter, kRowJitter), row_offset[i]});
        const double yaw = model::wrap_angle(row_yaw + rng.uniform(-kRowYaw, kRowYaw));
        model::SceneObject candidate(shape.name, shape, geom::Pose2{p.x, p.y, yaw});
        done = fits(candidate);
        if (done) placed.push_back(std::move(candidate));
      }
    }
    // scattered around its cluster's centre (rows: when the row has no room), then
    // around the other clusters' in turn.
    for (std::size_t c = 0; c < k && !done; ++c) {
      const geom::Vec2 centre = centres[(i + c) % k];
      const double cluster_yaw = yaws[(i + c) % k];
      for (std::size_t t = 0; t < o.max_draws && !done; ++t) {
        const geom::Vec2 p{centre.x + o.cluster_spread_m * model::standard_normal(rng),
                           centre.y + o.cluster_spread_m * model::standard_normal(rng)};
        const double yaw = model::wrap_angle(cluster_yaw + rng.uniform(-o.yaw_spread_rad, o.yaw_spread_rad));
        model::SceneObject candidate(shape.name, shape, geom::Pose2{p.x, p.y, yaw});
        done = fits(candidate);
        if (done) placed.push_back(std::move(candidate));
      }
    }
    if (!done) throw std::runtime_error("no room on the table for object " + shape.name);
  }
  return model::Scene::make(std::move(placed), gripper);
}

model::Scene paper_group(const model::ObjectLibrary& library, std::size_t objects, std::uint64_t seed) {
  model::Rng rng(seed);
  const std::vector<const model::ObjectShape*> shapes = draw_protocol_shapes(objects, library, rng);
  return place_in_a_row(shapes, rng);
}

}  // namespace mog::experiments
