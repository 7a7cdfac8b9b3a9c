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
  for (const std::size_t n : r.options.run.object_counts) {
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

std::string picking_plot_svg(const PickingExperimentResult& r) {
  // the paper's Table 1 (physical robot, 20 tables): success %, picked %, PPH.
  struct Paper {
    pick::PickMode mode;
    double success, success_ci, picked, picked_ci, pph, pph_ci;
  };
  constexpr Paper kPaper[] = {{pick::PickMode::multi, 83.33, 4.29, 99.52, 0.48, 340.08, 27.09},
                              {pick::PickMode::single, 73.31, 4.84, 97.77, 1.42, 212.59, 19.03}};
  viz::BarChart rates{.title = "(a) success rate and percent picked", .y_label = "%"};
  viz::BarChart pph{.title = "(b) picks per hour", .y_label = "PPH"};
  rates.groups = {"success rate", "picked"};
  pph.groups = {"PPH"};
  for (const PickingModeSummary& s : r.by_mode) {
    const bool multi = s.mode == pick::PickMode::multi;
    const std::string name = std::string(pick::to_string(s.mode)) + " (mog)";
    const std::string color = multi ? "#15803d" : "#2563eb";
    rates.series.push_back({.name = name, .color = color, .values = {s.success_rate_percent.mean, s.picked_percent.mean},
                            .errors = {s.success_rate_percent.ci95, s.picked_percent.ci95}});
    pph.series.push_back({.name = name, .color = color, .values = {s.pph.mean}, .errors = {s.pph.ci95}});
    for (const Paper& p : kPaper) {
      if (p.mode != s.mode) continue;
      const std::string paper = std::string(pick::to_string(s.mode)) + " (paper)";
      const std::string light = multi ? "#86efac" : "#93c5fd";
      rates.series.push_back({.name = paper, .color = light, .values = {p.success, p.picked}, .errors = {p.success_ci, p.picked_ci}});
      pph.series.push_back({.name = paper, .color = light, .values = {p.pph}, .errors = {p.pph_ci}});
    }
  }
  return viz::render_bar_charts_svg({rates, pph});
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
