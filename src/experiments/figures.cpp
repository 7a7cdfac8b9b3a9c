#include "mog/experiments/figures.hpp"

#include <algorithm>
#include <cstdio>

#include "mog/viz/bar_chart.hpp"

namespace mog::experiments {

namespace {

constexpr const char* kMethodColors[] = {"#15803d", "#dc2626", "#2563eb", "#f59e0b"};

std::string method_color(plan::Method m) { return kMethodColors[static_cast<int>(m) % 4]; }

}  // namespace

std::string planning_plot_svg(const PlanningExperimentResult& r) {
  viz::BarChart time{.title = "(a) planning time", .y_label = "mean planning time (s)", .log_scale = true};
  viz::BarChart sims{.title = "(b) simulations per plan", .y_label = "mean simulated candidates", .log_scale = true};
  for (const std::size_t n : r.options.object_counts) {
    time.groups.push_back(std::to_string(n) + " objects");
    sims.groups.push_back(std::to_string(n) + " objects");
  }
  for (const plan::Method m : r.options.methods) {
    viz::BarSeries t{.name = std::string(plan::to_string(m)), .color = method_color(m)};
    viz::BarSeries k{.name = std::string(plan::to_string(m)), .color = method_color(m)};
    for (const MethodSummary& s : r.by_method_and_objects) {
      if (s.method != m) continue;
      t.values.push_back(s.planning_time_s.mean);
      t.errors.push_back(s.planning_time_s.ci95);
      k.values.push_back(std::max(s.simulations.mean, 1e-3));
      k.errors.push_back(s.simulations.ci95);
    }
    time.series.push_back(std::move(t));
    sims.series.push_back(std::move(k));
  }
  return viz::render_bar_charts_svg({time, sims});
}

std::string conditions_plot_svg(const ConditionsExperimentResult& r) {
  viz::BarChart c{.title = "true negatives predicted by the necessary conditions", .y_label = "share of simulated failures (%)"};
  viz::BarSeries area{.name = "area", .color = "#f59e0b"};
  viz::BarSeries diameter{.name = "diameter alone", .color = "#7c3aed"};
  viz::BarSeries either{.name = "both conditions", .color = "#15803d"};
  for (const ConditionCounts& k : r.by_objects) {
    c.groups.push_back(std::to_string(k.objects) + " objects");
    area.values.push_back(100.0 * share(k.area_predicted, k.negatives));
    diameter.values.push_back(100.0 * share(k.either_predicted - k.area_predicted, k.negatives));
    either.values.push_back(100.0 * share(k.either_predicted, k.negatives));
  }
  c.series = {area, diameter, either};
  return viz::render_bar_chart_svg(c, 720.0);
}

std::string robustness_plot_svg(const RobustnessExperimentResult& r) {
  viz::BarChart held{.title = "(a) returned grasps that hold on the true scene", .y_label = "share of returned grasps (%)"};
  viz::BarChart sims{.title = "(b) simulations per plan", .y_label = "mean simulations"};
  for (const model::PoseSigma& s : r.options.noise) {
    char label[64];
    std::snprintf(label, sizeof label, "%.1f mm, %.1f deg", 1e3 * s.xy_m, s.theta_rad * 180.0 / 3.141592653589793);
    held.groups.emplace_back(label);
    sims.groups.emplace_back(label);
  }
  for (std::size_t p = 0; p < r.options.planners.size(); ++p) {
    const std::string color = kMethodColors[p % 4];
    viz::BarSeries h{.name = r.options.planners[p].name(), .color = color};
    viz::BarSeries k{.name = r.options.planners[p].name(), .color = color};
    for (const RobustnessSummary& s : r.summaries) {
      if (s.planner != p) continue;
      h.values.push_back(100.0 * share(s.held, s.found));
      k.values.push_back(s.simulations.mean);
      k.errors.push_back(s.simulations.ci95);
    }
    held.series.push_back(std::move(h));
    sims.series.push_back(std::move(k));
  }
  return viz::render_bar_charts_svg({held, sims});
}

}  // namespace mog::experiments
