#include "mog/viz/picking_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mog/viz/scene_render.hpp"

namespace mog::viz {

namespace {

constexpr const char* kGroupColor = "#2563eb";
constexpr const char* kPickedColor = "#16a34a";
constexpr const char* kLostColor = "#dc2626";

std::vector<geom::Vec2> ring_of(const physics::Rect& r) {
  const double hx = 0.5 * r.size_x_m;
  const double hy = 0.5 * r.size_y_m;
  return {{r.center.x - hx, r.center.y - hy}, {r.center.x + hx, r.center.y - hy}, {r.center.x + hx, r.center.y + hy},
          {r.center.x - hx, r.center.y + hy}};
}

RenderOptions cell_options(const physics::CellLayout& layout, double width_px) {
  RenderOptions o;
  o.width_px = width_px;
  o.areas.push_back({ring_of(layout.table), "#f5f5f4", "table"});
  o.areas.push_back({ring_of(layout.bin), "#e7e5e4", "bin"});
  Box view;
  view.add(o.areas[0].ring_W);
  view.add(o.areas[1].ring_W);
  view.inflate(0.03);
  view.ymax += 0.05;  // room for the caption
  o.view = view;
  o.labels = false;
  return o;
}

bool has(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace

std::vector<GraspMark> push_marks(const physics::Push& p, const model::Gripper& gripper) {
  const double closed = physics::push_jaw_travel_m(gripper);
  const geom::Vec2 end = p.start + p.length_m * geom::Vec2{std::cos(p.direction_rad), std::sin(p.direction_rad)};
  GraspMark from{.grasp = physics::push_start_pose(p), .left_travel_m = closed, .right_travel_m = closed};
  GraspMark to = from;
  to.grasp = {end.x, end.y, p.direction_rad};
  to.opacity = 0.35;
  return {from, to};
}

std::string render_attempt_svg(const model::Scene& table, const pick::AttemptRecord& a, const physics::CellLayout& layout,
                               double width_px) {
  RenderOptions o = cell_options(layout, width_px);
  const physics::Execution& e = a.execution;
  for (const model::SceneObject& obj : table.objects()) {
    const std::string& id = obj.id();
    if (has(e.picked, id)) {
      o.outlines.emplace_back(kPickedColor);
    } else if (has(e.dropped, id) || has(e.fell_off, id)) {
      o.outlines.emplace_back(kLostColor);
    } else if (has(a.group, id)) {
      o.outlines.emplace_back(kGroupColor);
    } else {
      o.outlines.emplace_back();
    }
  }
  char title[256];
  if (a.push) {
    std::snprintf(title, sizeof title, "attempt %zu: push %s %.0f mm to gather a group of %zu, %zu moved; %zu objects left",
                  a.index, a.pushed.c_str(), 1000.0 * a.push->length_m, a.group.size(), e.moved.size(), a.objects_after);
  } else {
    std::snprintf(title, sizeof title, "attempt %zu: group of %zu, %s, %zu picked; %zu objects left", a.index, a.group.size(),
                  std::string(physics::to_string(e.outcome)).c_str(), e.picked.size(), a.objects_after);
  }
  o.title = title;
  o.legend = {{kGroupColor, a.push ? "group to gather" : "planned group"}, {kPickedColor, "picked"}, {kLostColor, "dropped or lost"}};
  const std::vector<GraspMark> marks = a.push ? push_marks(*a.push, table.gripper()) : std::vector<GraspMark>{{.grasp = a.grasp}};
  return render_scene_svg(table, marks, o);
}

std::string render_final_table_svg(const model::Scene& table, const pick::PickingResult& r, const physics::CellLayout& layout,
                                   double width_px) {
  RenderOptions o = cell_options(layout, width_px);
  const pick::PickingMetrics m = pick::compute_metrics(r);
  char title[256];
  std::snprintf(title, sizeof title, "%s: %zu of %zu picked in %zu attempts, %.1f %% success, %.0f PPH",
                std::string(pick::to_string(r.mode)).c_str(), m.objects_picked, m.objects_total, m.attempts,
                m.success_rate_percent, m.pph);
  o.title = title;
  return render_scene_svg(table, {}, o);
}

}  // namespace mog::viz
